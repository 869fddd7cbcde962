// Captures stored as plain files, into a dataset:
//  - TUM RGB-D (vision.in.tum.de/data/datasets/rgbd-dataset/file_formats): `depth.txt`
//    (`timestamp filename` lines, `#` comments), 16-bit PNGs at 5000 per metre, kept
//    exactly with depth_scale 0.0002. Intrinsics: TUM's documented ROS defaults
//    (525, 525, 319.5, 239.5) unless given.
//  - Laser CSV as `rostopic echo -p /scan` writes sensor_msgs/LaserScan: a header naming
//    the columns (`%time` in ns, `field.angle_min` ... `field.ranges0..N-1`,
//    `field.intensities0..N-1`), one row a message; `inf`, `nan` and ranges outside
//    [range_min, range_max] are invalid beams (REP-117).
//  - 2-D scans as PCD files (pcd_scan.h: ascii, binary, binary_compressed), one file one scan,
//    taken in name order; points (x, y) in the laser frame, (0, 0, 0) a missing return.
//    PCD has no beam geometry: each point's beam is its angle atan2(y, x) on a grid whose
//    increment is the median gap between the sorted angles (or given), from the smallest
//    angle; two points on one beam keep the nearer. A file named by a number is stamped
//    with it as nanoseconds, otherwise files are one pose_gap apart in name order.
//  - Colour images as PNG files in a folder (the ACFR camera_2d_lidar_calibration layout:
//    images/<ns>.png beside lasers/<ns>.pcd), one file one pose, stamped like PCD files;
//    their intrinsics from a camera_info YAML when given, else the stream has none.
// A camera (TUM depth or colour images) and laser (CSV or PCD) are paired by time
// (pose_split.h: each frame its pose, the scans within pose_gap / 2 of it); either alone
// gives a one-device dataset.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "lkcalib/import/imported_dataset.h"
#include "lkcalib/import/pose_split.h"
#include "lkcalib/io/dataset.h"

namespace lkcalib {

struct FileImportOptions {
  std::string tum_folder;
  std::vector<std::string> laser_csvs;
  std::string pcd_folder;
  std::string color_folder;
  std::optional<PinholeCamera> color_intrinsics;  // none: the stream has no intrinsics
  double pcd_angle_increment = 0.0;               // rad; 0: from the points
  std::optional<DepthIntrinsics> intrinsics;      // fx, fy, cx, cy for TUM
  PoseSplitOptions split;
};

struct FileImport {
  Dataset dataset;
  std::vector<ImportedPose> poses;  // times and scan counts (no pixels)
};

FileImport ImportFiles(const FileImportOptions& options, const std::string& out);

// One `rostopic echo -p` LaserScan CSV: its scans (the first row's geometry) and their
// %time in seconds. Exposed for the fuzz target.
struct RostopicScans {
  LaserGeometry geometry;
  std::vector<LaserScanRecord> scans;
  std::vector<double> times;
};
RostopicScans ReadRostopicLaserCsv(const std::string& path);
RostopicScans ParseRostopicLaserCsv(const std::string& text, const std::string& path);

// Scans of points (one vector a scan) on one beam grid, as described above.
struct BinnedScans {
  LaserGeometry geometry;
  std::vector<LaserScanRecord> scans;
};
BinnedScans BinScans(const std::vector<std::vector<std::array<double, 2>>>& scans,
                     double angle_increment, const std::string& where);

}  // namespace lkcalib
