// A dataset folder (simulated, recorded or imported) to plane-line correspondences: io
// decodes each pose's depth PNG and laser CSV, extraction/extract.h turns them into a
// correspondence. Also the one reader and writer of the extraction options' names.
#pragma once

#include <ostream>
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

// Sets options->depth_correction from the method `method` of the calibration file at
// `calibration_path` (rt-depth's depth_correction), after checking that it is there, that
// the capture determined it and that it belongs to the dataset's nominal b fx; InputError
// naming the file and the field otherwise. Returns a line saying what was applied.
std::string ApplyDepthCorrectionFrom(const std::string& calibration_path, const std::string& method,
                                     const Dataset& dataset, const std::string& dataset_name,
                                     ExtractionOptions* options);

// One line a pose: the plane and line found, or why the pose was skipped.
std::string FormatExtractionLines(const ExtractionResult& result);

// `lkcalib extract`: the dataset's correspondences into `out` (atomically), the report on
// `log`. InputError when no pose gave both a plane and a line.
ExtractionResult ExtractDatasetToFile(const std::string& dataset_folder, const std::string& out,
                                      ExtractionOptions options,
                                      const std::string& depth_correction_file,
                                      const std::string& depth_correction_method,
                                      std::ostream& log);

}  // namespace lkcalib
