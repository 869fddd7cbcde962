// `lkcalib import`: a recording or plain files into a lkcalib-dataset/2 folder. One source
// of both devices (--bag: ros1_bag.h, --mcap: mcap_recording.h, --db3: rosbag2_sqlite.h,
// through stream_import.h), or
// a Kinect calibration toolbox folder (--kinect-toolbox: kinect_toolbox_import.h), or
// files of one device each (--tum for depth or --color-images; --laser-csv or --pcd for the
// laser), paired by
// time (file_import.h). The output folder must be new or empty; nothing is written before
// the input is decoded and checked.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "lkcalib/import/stream_import.h"

namespace lkcalib {

struct ImportRequest {
  std::string bag, mcap, db3;          // a recording (db3: a .db3 file or a rosbag2 folder)
  std::string tum, pcd;                // or files: a TUM RGB-D folder, a folder of PCD scans
  std::string kinect_toolbox;          // or a folder in the Kinect calibration toolbox's layout
  std::string depth_unit;              // its depth unit (lkcalib-depth-unit/1 or the toolbox's)
  std::string roi_polygons;            // its hand-drawn polygons, the poses' ROIs
  std::string color_images;            // a folder of colour PNGs, one a pose
  std::string color_intrinsics;        // their camera_info YAML (optional)
  std::vector<std::string> laser_csv;  // `rostopic echo -p` LaserScan CSV files
  std::string out;
  std::string poses_at;    // "T1,T2,...", s from the recording's start; empty: by gaps
  std::string intrinsics;  // "fx,fy,cx,cy" of the TUM depth camera; empty: TUM's defaults
  StreamImportOptions stream;
  double pcd_angle_increment = 0.0;  // 0: from the points
};

// Imports, one line a pose on `log`, notes on `notes`; InputError naming the flag or the
// file on bad input.
void ImportToDataset(ImportRequest request, std::ostream& log, std::ostream& notes);

}  // namespace lkcalib
