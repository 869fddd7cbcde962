// A dataset's colour camera and laser to plane-line correspondences in the colour camera's
// frame (the Zhang-Pless setting, Zhang & Pless, IROS 2004): per pose the board found in
// the image (vision/board_detection.h), its plane from the board's pose with that plane's
// covariance (vision/board_pose.h), and the laser's target segment found near the board
// (extraction/laser_line.h, as for a depth plane) fitted by a line. The correspondences
// say `frame_plane: camera`; the same solvers then give camera_from_laser.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "lkcalib/extraction/laser_line.h"
#include "lkcalib/io/correspondences.h"
#include "lkcalib/io/dataset.h"
#include "lkcalib/io/target.h"
#include "lkcalib/vision/board_pose.h"

namespace lkcalib {

struct ColorExtractionOptions {
  LineExtractionOptions line;
  bool use_ground_truth_beams = false;      // simulated data: the true beam interval
  std::optional<PinholeCamera> intrinsics;  // replaces the stream's (or gives the missing)
  double max_rms_px = 1.0;   // a board whose reprojection rms is larger is not trusted
  bool planes_only = false;  // the dataset's laser left out: the boards' planes alone
};

struct ColorPoseExtraction {
  int id = 0;
  bool ok = false;
  std::string problem;
  BoardDetection detection;
  BoardPose board;
  LineFit line;
  PoseObservation observation;  // meaningful when ok
};

struct ColorExtractionResult {
  CorrespondenceSet correspondences;  // the poses that gave one
  std::vector<ColorPoseExtraction> poses;
  PinholeCamera camera;  // the intrinsics used
};

// The camera's intrinsics: `options.intrinsics`, else the stream's; InputError naming the
// manifest when the dataset has no colour stream or neither gives intrinsics.
PinholeCamera ColorIntrinsics(const Dataset& dataset, const ColorExtractionOptions& options);

// Poses without a colour frame or a scan, or whose board or segment is not found, are
// skipped and said why.
ColorExtractionResult ExtractColorDataset(const Dataset& dataset, const BoardTarget& target,
                                          const ColorExtractionOptions& options);

// One line a pose: the board's points, rms and plane 1-sigma, the laser segment; or why
// the pose was skipped.
std::string FormatColorExtractionLines(const ColorExtractionResult& result);

// The target file: `target_path`, else the dataset's own `target.yaml` (what the simulator
// writes); InputError saying which flag to give when neither is there.
BoardTarget ResolveTarget(const std::string& target_path, const std::string& dataset_folder);

// `lkcalib extract --camera color`: the correspondences into `out`, the report on `log`.
// InputError when no pose gave a board and a laser line.
ColorExtractionResult ExtractColorDatasetToFile(const std::string& dataset_folder,
                                                const std::string& out,
                                                const std::string& target_path,
                                                const std::string& intrinsics_path,
                                                ColorExtractionOptions options, std::ostream& log);

}  // namespace lkcalib
