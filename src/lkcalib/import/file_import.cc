#include "lkcalib/import/file_import.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/common/median.h"
#include "lkcalib/import/pcd_scan.h"
#include "lkcalib/io/csv.h"
#include "lkcalib/io/png.h"
#include "lkcalib/io/read_file.h"

namespace lkcalib {

namespace fs = std::filesystem;

namespace {

// A number as rostopic prints it (Python repr: 1.5, inf, -inf, nan); nullopt otherwise.
std::optional<double> ParseNumber(const std::string& text) {
  if (text.empty()) return std::nullopt;
  if (text == "inf" || text == "+inf") return INFINITY;
  if (text == "-inf") return -INFINITY;
  if (text == "nan" || text == "-nan") return NAN;
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

RostopicScans ParseRostopicLaserCsv(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line))
    throw InputError(path +
                     ": header: expected the `rostopic echo -p` header line, got an empty file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = SplitCsvLine(line);
  std::map<std::string, size_t> column;
  for (size_t i = 0; i < header.size(); ++i) column.emplace(header[i], i);
  auto require = [&](const std::string& name) {
    const auto it = column.find(name);
    if (it == column.end())
      throw InputError(path + ": header: expected a column " + name +
                       " (a `rostopic echo -p` sensor_msgs/LaserScan CSV)");
    return it->second;
  };
  const size_t time_column = require("%time");
  const size_t angle_min = require("field.angle_min");
  const size_t angle_increment = require("field.angle_increment");
  const size_t range_min = require("field.range_min");
  const size_t range_max = require("field.range_max");
  std::vector<size_t> ranges, intensities;
  for (size_t k = 0;; ++k) {
    const auto it = column.find("field.ranges" + std::to_string(k));
    if (it == column.end()) break;
    ranges.push_back(it->second);
  }
  for (size_t k = 0; k < ranges.size(); ++k) {
    const auto it = column.find("field.intensities" + std::to_string(k));
    if (it == column.end()) break;
    intensities.push_back(it->second);
  }
  if (ranges.size() < 2)
    throw InputError(path + ": header: expected columns field.ranges0, field.ranges1, ...");
  if (intensities.size() != ranges.size()) intensities.clear();

  RostopicScans result;
  ForEachCsvRow(in, [&](const std::vector<std::string>& fields, int line_number) {
    const std::string where = path + ": line " + std::to_string(line_number);
    if (fields.size() != header.size())
      throw InputError(where + ": expected " + std::to_string(header.size()) +
                       " fields as the header, got " + std::to_string(fields.size()));
    auto number = [&](size_t index, const std::string& name) {
      const std::optional<double> value = ParseNumber(fields[index]);
      if (!value || !std::isfinite(*value))
        throw InputError(where + ": " + name + ": expected a finite number, got \"" +
                         EscapeNonPrintable(fields[index]) + "\"");
      return *value;
    };
    LaserGeometry geometry;
    geometry.angle_min = number(angle_min, "field.angle_min");
    geometry.angle_increment = number(angle_increment, "field.angle_increment");
    geometry.range_min = number(range_min, "field.range_min");
    geometry.range_max = number(range_max, "field.range_max");
    geometry.beams = static_cast<int>(ranges.size());
    if (geometry.angle_increment == 0.0 || !(geometry.range_min >= 0.0) ||
        !(geometry.range_max > geometry.range_min))
      throw InputError(where +
                       ": field.angle_increment, field.range_min, field.range_max: "
                       "expected a non-zero increment and 0 <= range_min < range_max");
    if (result.scans.empty()) {
      result.geometry = geometry;
    } else if (std::abs(geometry.angle_min - result.geometry.angle_min) > 1e-9 ||
               std::abs(geometry.angle_increment - result.geometry.angle_increment) > 1e-12) {
      throw InputError(where +
                       ": field.angle_min, field.angle_increment: expected the first "
                       "row's geometry");
    }
    const double time = number(time_column, "%time") * 1e-9;
    LaserScanRecord scan;
    scan.angles.resize(ranges.size());
    scan.ranges.resize(ranges.size());
    scan.intensities.resize(ranges.size());
    for (size_t k = 0; k < ranges.size(); ++k) {
      scan.angles[k] =
          result.geometry.angle_min + static_cast<double>(k) * result.geometry.angle_increment;
      const std::optional<double> r = ParseNumber(fields[ranges[k]]);
      if (!r)
        throw InputError(where + ": field.ranges" + std::to_string(k) +
                         ": expected a number, inf or nan, got \"" +
                         EscapeNonPrintable(fields[ranges[k]]) + "\"");
      if (std::isfinite(*r) && *r >= geometry.range_min && *r <= geometry.range_max)
        scan.ranges[k] = *r;
      if (!intensities.empty()) {
        const std::optional<double> i = ParseNumber(fields[intensities[k]]);
        if (i && std::isfinite(*i)) scan.intensities[k] = *i;
      }
    }
    result.scans.push_back(std::move(scan));
    result.times.push_back(time);
  });
  if (result.scans.empty()) throw InputError(path + ": expected at least one scan row");
  return result;
}

RostopicScans ReadRostopicLaserCsv(const std::string& path) {
  return ParseRostopicLaserCsv(ReadWholeFile(path, "laser CSV"), path);
}

BinnedScans BinScans(const std::vector<std::vector<std::array<double, 2>>>& scans,
                     double angle_increment, const std::string& where) {
  std::vector<double> gaps;
  double lowest = INFINITY, highest = -INFINITY;
  for (const auto& scan : scans) {
    std::vector<double> angles;
    for (const auto& p : scan) angles.push_back(std::atan2(p[1], p[0]));
    std::sort(angles.begin(), angles.end());
    for (size_t i = 1; i < angles.size(); ++i) {
      if (angles[i] - angles[i - 1] > 1e-6) gaps.push_back(angles[i] - angles[i - 1]);
    }
    if (!angles.empty())
      lowest = std::min(lowest, angles.front()), highest = std::max(highest, angles.back());
  }
  if (!std::isfinite(lowest)) throw InputError(where + ": expected at least one return");
  if (angle_increment <= 0.0) {
    if (gaps.empty())
      throw InputError(where +
                       ": angle increment: expected two returns at "
                       "different angles to infer it (or give it)");
    angle_increment = UpperMedian(gaps);  // one of the gaps: the scan's step
  }
  const double span = (highest - lowest) / angle_increment;
  if (!(span < 100000.0))
    throw InputError(where + ": angle increment: " + std::to_string(angle_increment) +
                     " rad gives more than 100000 beams");
  BinnedScans binned;
  binned.geometry.angle_min = lowest;
  binned.geometry.angle_increment = angle_increment;
  binned.geometry.beams = static_cast<int>(std::lround(span)) + 1;
  double range_min = INFINITY, range_max = 0;
  for (const auto& scan : scans) {
    LaserScanRecord record;
    const auto n = static_cast<size_t>(binned.geometry.beams);
    record.angles.resize(n);
    record.ranges.resize(n);
    record.intensities.resize(n);
    for (size_t k = 0; k < n; ++k)
      record.angles[k] = lowest + static_cast<double>(k) * angle_increment;
    for (const auto& p : scan) {
      const double r = std::hypot(p[0], p[1]);
      const long k = std::lround((std::atan2(p[1], p[0]) - lowest) / angle_increment);
      if (k < 0 || k >= binned.geometry.beams) continue;
      auto& beam = record.ranges[static_cast<size_t>(k)];
      if (!beam || r < *beam) beam = r;
      range_min = std::min(range_min, r);
      range_max = std::max(range_max, r);
    }
    binned.scans.push_back(std::move(record));
  }
  binned.geometry.range_min = range_min;
  binned.geometry.range_max = range_max;
  return binned;
}

namespace {

// The files of a folder with that extension, in name order; InputError when there is none.
std::vector<std::string> FilesOf(const std::string& folder, const std::string& extension,
                                 const std::string& what) {
  std::vector<std::string> files;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    if (entry.path().extension() == extension) files.push_back(entry.path().string());
  }
  if (error) throw InputError(folder + ": cannot list the " + what + " folder");
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(folder + ": expected " + extension + " files");
  return files;
}

// Files named by a number are stamped with it (ns); otherwise they are 2 pose_gap apart in
// name order.
std::vector<double> FileTimes(const std::vector<std::string>& files, double pose_gap) {
  bool stamped = true;
  for (const std::string& file : files) {
    const std::string stem = fs::path(file).stem().string();
    stamped = stamped && !stem.empty() && stem.size() < 20 &&
              std::all_of(stem.begin(), stem.end(), [](char c) { return c >= '0' && c <= '9'; });
  }
  std::vector<double> times;
  for (size_t f = 0; f < files.size(); ++f)
    times.push_back(stamped ? std::stod(fs::path(files[f]).stem().string()) * 1e-9
                            : static_cast<double>(f) * 2.0 * pose_gap);
  return times;
}

}  // namespace

FileImport ImportFiles(const FileImportOptions& options, const std::string& out) {
  RequireEmptyOutput(out);
  if (options.tum_folder.empty() && options.laser_csvs.empty() && options.pcd_folder.empty() &&
      options.color_folder.empty())
    throw InputError(out +
                     ": input: expected a TUM folder, colour images, laser CSV files or a PCD "
                     "folder");
  if (!options.tum_folder.empty() && !options.color_folder.empty())
    throw InputError(options.color_folder +
                     ": input: expected a TUM folder or colour images, not both (one camera a "
                     "file import)");
  if (!options.laser_csvs.empty() && !options.pcd_folder.empty())
    throw InputError(options.pcd_folder +
                     ": input: expected laser CSV files or a PCD folder, "
                     "not both");
  // Depth: TUM.
  std::vector<double> depth_times;
  std::vector<std::string> depth_files;
  const std::string where = !options.tum_folder.empty()     ? options.tum_folder
                            : !options.color_folder.empty() ? options.color_folder
                            : !options.pcd_folder.empty()   ? options.pcd_folder
                                                            : options.laser_csvs.front();
  if (!options.tum_folder.empty()) {
    const std::string list = (fs::path(options.tum_folder) / "depth.txt").string();
    std::istringstream in(ReadWholeFile(list, "TUM depth list"));
    std::string line;
    int line_number = 0;
    while (std::getline(in, line)) {
      ++line_number;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '#') continue;
      std::istringstream fields(line);
      std::string stamp, file, extra;
      fields >> stamp >> file;
      const std::optional<double> time = ParseNumber(stamp);
      if (!time || file.empty() || (fields >> extra))
        throw InputError(list + ": line " + std::to_string(line_number) +
                         ": expected `timestamp filename`, got \"" + EscapeNonPrintable(line) +
                         "\"");
      depth_times.push_back(*time);
      depth_files.push_back((fs::path(options.tum_folder) / file).string());
    }
    if (depth_times.empty()) throw InputError(list + ": expected at least one depth frame");
  }
  // Laser: CSV files or PCD files.
  std::vector<double> scan_times;
  std::vector<int> scan_groups;
  std::vector<LaserScanRecord> scans;
  std::optional<LaserGeometry> geometry;
  for (size_t f = 0; f < options.laser_csvs.size(); ++f) {
    RostopicScans file = ReadRostopicLaserCsv(options.laser_csvs[f]);
    if (!geometry) geometry = file.geometry;
    if (file.geometry.beams != geometry->beams ||
        std::abs(file.geometry.angle_min - geometry->angle_min) > 1e-9 ||
        std::abs(file.geometry.angle_increment - geometry->angle_increment) > 1e-12)
      throw InputError(options.laser_csvs[f] +
                       ": field.angle_min, field.angle_increment, "
                       "field.ranges: expected the geometry of " +
                       options.laser_csvs.front());
    for (size_t i = 0; i < file.scans.size(); ++i) {
      scans.push_back(std::move(file.scans[i]));
      scan_times.push_back(file.times[i]);
      scan_groups.push_back(static_cast<int>(f));
    }
  }
  if (!options.pcd_folder.empty()) {
    const std::vector<std::string> files = FilesOf(options.pcd_folder, ".pcd", "PCD");
    std::vector<std::vector<std::array<double, 2>>> points;
    points.reserve(files.size());
    for (const std::string& file : files) points.push_back(ReadPcdPoints(file));
    BinnedScans binned = BinScans(points, options.pcd_angle_increment, options.pcd_folder);
    geometry = binned.geometry;
    const std::vector<double> times = FileTimes(files, options.split.pose_gap);
    for (size_t f = 0; f < files.size(); ++f) {
      scans.push_back(std::move(binned.scans[f]));
      scan_times.push_back(times[f]);
      scan_groups.push_back(static_cast<int>(f));
    }
  }
  // Colour: one PNG a pose, its frames in place of the depth ones (decoded and checked
  // with the poses, before anything is written).
  if (!options.color_folder.empty()) {
    depth_files = FilesOf(options.color_folder, ".png", "colour image");
    depth_times = FileTimes(depth_files, options.split.pose_gap);
  }

  const std::vector<SelectedPose> selected =
      SplitPoses(depth_times, scan_times, scan_groups, options.split, where);
  Dataset header;
  std::vector<ImportedPose> poses;
  if (!options.tum_folder.empty()) {
    DepthIntrinsics intrinsics;
    intrinsics.fx = 525.0, intrinsics.fy = 525.0, intrinsics.cx = 319.5, intrinsics.cy = 239.5;
    if (options.intrinsics) intrinsics = *options.intrinsics;
    intrinsics.depth_scale = 1.0 / 5000.0;
    intrinsics.raw_offset = 0.0;
    bool sized = false;
    for (const SelectedPose& s : selected) {
      const std::string& file = depth_files[*s.depth];
      const GrayImage image = ReadGrayPng(file);
      if (image.bit_depth != 16)
        throw InputError(file + ": expected a 16-bit TUM depth PNG (5000 per metre), got 8 bits");
      if (!sized) intrinsics.width = image.width, intrinsics.height = image.height, sized = true;
      if (image.width != intrinsics.width || image.height != intrinsics.height)
        throw InputError(file + ": size: expected " + std::to_string(intrinsics.width) + "x" +
                         std::to_string(intrinsics.height) + " as the first pose's");
      ImportedPose pose;
      pose.depth = DepthImage{image.width, image.height, image.values};
      pose.time = s.time;
      poses.push_back(std::move(pose));
    }
    header.AddStream("depth", StreamKind::kDepth).depth = intrinsics;
  } else if (!options.color_folder.empty()) {
    PinholeCamera camera;
    if (options.color_intrinsics) camera = *options.color_intrinsics;
    for (size_t p = 0; p < selected.size(); ++p) {
      const std::string& file = depth_files[*selected[p].depth];
      ColorImage image = ReadColorPng(file);
      if (p == 0 && !options.color_intrinsics)
        camera.width = image.width, camera.height = image.height;
      if (image.width != camera.width || image.height != camera.height)
        throw InputError(
            file + ": size: expected " + std::to_string(camera.width) + "x" +
            std::to_string(camera.height) +
            (options.color_intrinsics ? " as the intrinsics say" : " as the first image's"));
      ImportedPose pose;
      pose.color = std::move(image);
      pose.time = selected[p].time;
      poses.push_back(std::move(pose));
    }
    DatasetStream& stream = header.AddStream("camera", StreamKind::kColor);
    stream.camera = camera;
    stream.intrinsics_known = options.color_intrinsics.has_value();
  } else {
    for (const SelectedPose& s : selected) {
      ImportedPose pose;
      pose.time = s.time;
      poses.push_back(std::move(pose));
    }
  }
  if (geometry) header.AddStream("laser", StreamKind::kLaser).laser = *geometry;
  double start = std::numeric_limits<double>::infinity();  // the earliest time of either
  for (double t : depth_times) start = std::min(start, t);
  for (double t : scan_times) start = std::min(start, t);
  for (size_t p = 0; p < selected.size(); ++p) {
    LaserScanSeries& inside = poses[p].all_scans;
    for (size_t i : selected[p].scans) {
      inside.times.push_back(scan_times[i] - start);
      inside.scans.push_back(scans[i]);
    }
    poses[p].scans = static_cast<int>(inside.scans.size());
    if (!inside.scans.empty()) poses[p].laser = MedianScan(inside.scans);
    // Every scan of a static pose is kept (laser-noise reads it); a single scan is its median.
    if (inside.scans.size() < 2) inside = {};
  }
  std::string source = "imported:";
  if (!options.tum_folder.empty()) source += " TUM " + options.tum_folder;
  if (!options.laser_csvs.empty())
    source += " laser CSV " + options.laser_csvs.front() +
              (options.laser_csvs.size() > 1
                   ? " and " + std::to_string(options.laser_csvs.size() - 1) + " more"
                   : "");
  if (!options.pcd_folder.empty()) source += " PCD " + options.pcd_folder;
  if (!options.color_folder.empty()) source += " colour images " + options.color_folder;
  header.source = source;
  FileImport result;
  result.dataset = WriteImportedDataset(out, header, poses);
  for (ImportedPose& pose : poses) pose.depth.reset(), pose.color.reset(), pose.laser.reset();
  result.poses = std::move(poses);
  return result;
}

}  // namespace lkcalib
