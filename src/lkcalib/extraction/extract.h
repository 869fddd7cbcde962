// A dataset (simulated, recorded or imported) to plane-line correspondences: per pose the
// RANSAC plane of the depth ROI and the laser points of the target segment projected onto
// their fitted line — the input of the paper's Eq. (4).
#pragma once

#include <string>
#include <vector>

#include "lkcalib/extraction/depth_plane.h"
#include "lkcalib/extraction/laser_line.h"
#include "lkcalib/io/correspondences.h"
#include "lkcalib/io/dataset.h"

namespace lkcalib {

struct ExtractionOptions {
  PlaneExtractionOptions plane;
  LineExtractionOptions line;
  bool use_ground_truth_beams = false;  // simulated data: the true beam interval
};

struct PoseExtraction {
  int id = 0;
  bool ok = false;
  std::string problem;  // why the pose was skipped
  PlaneFit plane;
  LineFit line;
};

struct ExtractionResult {
  CorrespondenceSet correspondences;
  std::vector<PoseExtraction> poses;  // every pose of the dataset, in order
};

// Poses whose plane or line cannot be found are skipped and reported; the caller decides
// whether what is left is enough.
ExtractionResult ExtractCorrespondences(const Dataset& dataset, const ExtractionOptions& options);

}  // namespace lkcalib
