// `lkcalib import` (import/import_request.h): a ROS 1 bag, a ROS 2 MCAP or sqlite3 bag, a Kinect
// calibration toolbox folder, or TUM,
// rostopic CSV and PCD files into a lkcalib-dataset/2 folder; flags to ImportRequest.
#include <iostream>
#include <memory>

#include "lkcalib/cli/commands.h"
#include "lkcalib/import/import_request.h"

namespace lkcalib {

CommandRunner AddImportCommand(CLI::App* app) {
  auto args = std::make_shared<ImportRequest>();
  app->add_option("--bag", args->bag, "ROS1 bag (LaserScan, Image, CameraInfo)");
  app->add_option("--mcap", args->mcap, "ROS 2 MCAP file (CDR LaserScan, Image, CameraInfo)");
  app->add_option("--db3", args->db3,
                  "ROS 2 sqlite3 bag: a .db3 file, or the bag folder with its metadata.yaml");
  app->add_option("--tum", args->tum, "TUM RGB-D folder (depth.txt, 16-bit PNG at 5000/m)");
  app->add_option("--laser-csv", args->laser_csv,
                  "`rostopic echo -p` LaserScan CSV files (each row a scan)");
  app->add_option("--pcd", args->pcd, "Folder of 2-D scans as PCD files (one file a scan)");
  app->add_option("--kinect-toolbox", args->kinect_toolbox,
                  "Folder in the Kinect calibration toolbox's layout (NNNN-d.pgm, NNNN-c1.jpg)");
  app->add_option("--depth-unit", args->depth_unit,
                  "With --kinect-toolbox: the depth unit (lkcalib-depth-unit/1 or the toolbox's "
                  "YAML) the raw disparity is converted with (default: nominal Kinect)");
  app->add_option("--roi-polygons", args->roi_polygons,
                  "With --kinect-toolbox: YAML map NNNN-d.pgm: [[u, v], ...] of the target's "
                  "polygons, written as the poses' ROIs");
  app->add_option("--color-images", args->color_images,
                  "Folder of colour PNGs, one a pose (named by ns timestamps: paired by time)");
  app->add_option("--color-intrinsics", args->color_intrinsics,
                  "camera_info YAML of the colour camera (ROS camera_calibration's file)");
  app->add_option("--out", args->out, "Dataset folder to write (new or empty)")->required();
  app->add_option("--scan-topic", args->stream.scan_topic,
                  "LaserScan topic (default: the one LaserScan topic)");
  app->add_option("--depth-topic", args->stream.depth_topic,
                  "Depth Image topic, 16UC1 or 32FC1 (default: the one Image topic)");
  app->add_option("--camera-info-topic", args->stream.camera_info_topic,
                  "CameraInfo topic (default: the depth topic's sibling camera_info)");
  app->add_option("--color-topic", args->stream.color_topic,
                  "Colour Image topic (rgb8, bgr8, mono8...; only when named)");
  app->add_option("--color-camera-info-topic", args->stream.color_info_topic,
                  "Its CameraInfo (default: the colour topic's sibling camera_info)");
  app->add_flag("--no-depth", args->stream.no_depth,
                "Import the laser alone (poses from the scans' gaps or --poses-at)");
  app->add_flag("--no-laser", args->stream.no_laser, "Import the depth camera alone");
  app->add_option("--pose-gap", args->stream.pose_gap,
                  "A new pose starts when depth frames are more than this apart, s")
      ->capture_default_str();
  app->add_option("--poses-at", args->poses_at,
                  "Explicit pose times T1,T2,..., s from the recording's start");
  app->add_option("--baseline", args->stream.baseline,
                  "Depth camera's stereo baseline, m (not in CameraInfo; Kinect 0.075)")
      ->capture_default_str();
  app->add_option("--intrinsics", args->intrinsics,
                  "fx,fy,cx,cy of the TUM depth camera (default TUM's 525,525,319.5,239.5)");
  app->add_option("--pcd-angle-increment", args->pcd_angle_increment,
                  "Beam spacing of the PCD scans, rad (default: from the points)");
  return [args] {
    ImportToDataset(*args, std::cout, std::cerr);
    return 0;
  };
}

}  // namespace lkcalib
