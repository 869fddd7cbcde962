#include "lkcalib/pipeline/laser_noise_dataset.h"

#include <filesystem>
#include <iomanip>

#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/dataset.h"
#include "lkcalib/io/dataset_files.h"

namespace lkcalib {

LaserNoise MeasureDatasetLaserNoise(const std::string& dataset_folder, int pose,
                                    const LaserNoiseOptions& options, const std::string& out,
                                    std::ostream& log) {
  const Dataset dataset = ReadDataset(dataset_folder);
  const DatasetStream* laser = dataset.Find(StreamKind::kLaser);
  if (!laser) throw InputError(dataset.Path("dataset.yaml") + ": streams: expected a laser stream");
  if (pose < 0 || pose >= static_cast<int>(dataset.poses.size()))
    throw InputError(dataset.Path("dataset.yaml") + ": --pose: expected 0.." +
                     std::to_string(dataset.poses.size() - 1) + ", got " + std::to_string(pose));
  const DatasetPose& entry = dataset.poses[pose];
  const auto raw = entry.raw.find(laser->name);
  if (raw == entry.raw.end())
    throw InputError(dataset.Path("dataset.yaml") + ": pose " + std::to_string(entry.id) +
                     ": raw." + laser->name +
                     ": missing (every scan of the pose; `lkcalib import` writes it)");
  const std::string file = dataset.Path(raw->second);
  const LaserScanSeries series = ReadLaserScansCsv(file, laser->laser);
  LaserNoise noise = MeasureLaserNoise(series, options, file);
  log << file << ": " << series.scans.size() << " scans; static span " << noise.first_scan << ".."
      << noise.last_scan << " ("
      << (noise.span_found
              ? "found: ends before the first scan, after " + std::to_string(options.settle) +
                    ", whose median change from the last exceeds " +
                    Fixed(options.motion_factor, 2) + " x the median change so far"
              : std::string("given"))
      << ")\n";
  log << "range (m)   beams  outliers  sigma (mm)  median beam sigma (mm)  dropout\n";
  for (const RangeNoise& r : noise.ranges) {
    log << std::fixed << std::setprecision(1) << std::setw(4) << r.from << "-" << std::left
        << std::setw(6) << r.to << std::right << std::setw(6) << r.beams << std::setw(10)
        << r.outliers << std::setw(12) << std::setprecision(2) << 1e3 * r.sigma << std::setw(24)
        << 1e3 * r.sigma_median << std::setw(9) << std::setprecision(3) << r.dropout << "\n";
  }
  if (!out.empty()) {
    std::filesystem::create_directories(out);
    const std::filesystem::path folder(out);
    WriteFileAtomically((folder / "beams.csv").string(), FormatBeamNoiseCsv(noise));
    WriteFileAtomically((folder / "ranges.csv").string(), FormatRangeNoiseCsv(noise));
    WriteFileAtomically((folder / "motion.csv").string(), FormatMotionCsv(noise, series));
    log << "wrote " << out << ": beams.csv, ranges.csv, motion.csv\n";
  }
  return noise;
}

}  // namespace lkcalib
