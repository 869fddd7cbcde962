// A dataset folder (simulated, recorded or imported) to plane-line correspondences: io
// decodes each pose's depth PNG and laser CSV, extraction/extract.h turns them into a
// correspondence. Also the one reader and writer of the extraction options' names.
#pragma once

#include <string>
#include <vector>

#include "lkcalib/extraction/extract.h"
#include "lkcalib/io/correspondences.h"
#include "lkcalib/io/dataset.h"
#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {

struct ExtractionResult {
  CorrespondenceSet correspondences;  // the poses that gave one
  std::vector<PoseExtraction> poses;  // every pose of the dataset, in order
};

// Poses whose plane or line cannot be found are skipped and reported; the caller decides
// whether what is left is enough. The back-projected cloud is kept only for the pose
// `keep_cloud_of` (figures); the plane inliers are kept for all.
ExtractionResult ExtractDataset(const Dataset& dataset, const ExtractionOptions& options,
                                int keep_cloud_of = -1);

// The `extraction:` map of a config: plane_threshold, ransac_iterations,
// laser_line_threshold, project_onto_line, use_ground_truth_beams, laser_line_seed; unknown
// keys are errors. Checked.
ExtractionOptions ParseExtractionOptions(const YAML::Node& node, const YamlContext& context,
                                         const std::string& field);
// Every option, resolved, under the same names (flow style).
std::string FormatExtractionOptions(const ExtractionOptions& options);

}  // namespace lkcalib
