// `lkcalib laser-noise`: the random range error of a dataset's laser from one static pose's
// every scan (the laser stream's raw file, laser/NNN_scans.csv, which `import` keeps), as
// sensor/laser_noise.h measures it. Writes OUT/beams.csv, OUT/ranges.csv and OUT/motion.csv
// (sensor/laser_noise.h gives their columns) and prints the span used, how it was found,
// and sigma by range.
#pragma once

#include <ostream>
#include <string>

#include "lkcalib/sensor/laser_noise.h"

namespace lkcalib {

// InputError naming the dataset and the field when the pose is not there or has no scans
// file; `out` may be empty (print only), otherwise a folder (created; files replaced).
LaserNoise MeasureDatasetLaserNoise(const std::string& dataset, int pose,
                                    const LaserNoiseOptions& options, const std::string& out,
                                    std::ostream& log);

}  // namespace lkcalib
