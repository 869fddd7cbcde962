#include "lkcalib/io/dataset_files.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/csv.h"
#include "lkcalib/io/png.h"

namespace lkcalib {

LaserScanRecord ReadLaserCsv(const std::string& path, const LaserGeometry& geometry) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open laser scan");
  std::string line;
  if (!std::getline(in, line))
    throw InputError(path + ": header: expected a header line, got an empty file");
  LaserScanRecord scan;
  ForEachCsvRow(in, [&](const std::vector<std::string>& fields, int line_number) {
    const std::string where = path + ": line " + std::to_string(line_number) + ": ";
    if (fields.size() < 3) throw InputError(where + "expected index,angle,range[,intensity]");
    auto parse = [&](const std::string& text, const char* name) {
      return ParseCsvNumber(text, where, name, true);
    };
    const std::optional<double> index = parse(fields[0], "index");
    if (!index || *index != static_cast<double>(scan.angles.size())) {
      throw InputError(where + "index: expected " + std::to_string(scan.angles.size()) + ", got '" +
                       fields[0] + "'");
    }
    const std::optional<double> angle = parse(fields[1], "angle");
    if (!angle) throw InputError(where + "angle: expected a number");
    std::optional<double> range = parse(fields[2], "range");
    if (range && (*range < 0.0)) throw InputError(where + "range: expected >= 0 metres or empty");
    scan.angles.push_back(*angle);
    scan.ranges.push_back(range);
    scan.intensities.push_back(fields.size() > 3 ? parse(fields[3], "intensity") : std::nullopt);
  });
  if (static_cast<int>(scan.angles.size()) != geometry.beams) {
    throw InputError(path + ": beams: expected " + std::to_string(geometry.beams) +
                     " rows (laser.beams), got " + std::to_string(scan.angles.size()));
  }
  return scan;
}

namespace {

// index,angle,range[,intensity] rows, exact decimals, empty fields for missing values.
std::string FormatScanCsv(const LaserScanRecord& scan, bool intensities) {
  std::ostringstream out;
  out << (intensities ? "index,angle,range,intensity\n" : "index,angle,range\n");
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (size_t i = 0; i < scan.angles.size(); ++i) {
    out << i << "," << scan.angles[i] << ",";
    if (scan.ranges[i]) out << *scan.ranges[i];
    if (intensities) {
      out << ",";
      if (scan.intensities[i]) out << *scan.intensities[i];
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace

std::string FormatLaserCsv(const LaserScanRecord& scan) { return FormatScanCsv(scan, true); }

std::string FormatRangesCsv(const LaserScanRecord& scan) { return FormatScanCsv(scan, false); }

std::string FormatLaserScansCsv(const LaserScanSeries& series) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  out << "time";
  const size_t beams = series.scans.empty() ? 0 : series.scans.front().ranges.size();
  for (size_t b = 0; b < beams; ++b) out << "," << b;
  out << "\n";
  for (size_t s = 0; s < series.scans.size(); ++s) {
    out << series.times.at(s);
    for (const std::optional<double>& range : series.scans[s].ranges) {
      out << ",";
      if (range) out << *range;
    }
    out << "\n";
  }
  return out.str();
}

LaserScanSeries ReadLaserScansCsv(const std::string& path, const LaserGeometry& geometry) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the laser scans file");
  std::string line;
  if (!std::getline(in, line) || line.rfind("time", 0) != 0)
    throw InputError(path + ": header: expected time,0,1,... (one column a beam)");
  LaserScanSeries series;
  ForEachCsvRow(in, [&](const std::vector<std::string>& fields, int line_number) {
    const std::string where = path + ": line " + std::to_string(line_number) + ": ";
    if (fields.size() != static_cast<size_t>(geometry.beams) + 1)
      throw InputError(where + "expected a time and " + std::to_string(geometry.beams) +
                       " ranges, got " + std::to_string(fields.size()) + " fields");
    series.times.push_back(*ParseCsvNumber(fields[0], where, "time", false));
    LaserScanRecord scan;
    for (int b = 0; b < geometry.beams; ++b) {
      scan.angles.push_back(geometry.angle_min + b * geometry.angle_increment);
      scan.ranges.push_back(
          ParseCsvNumber(fields[static_cast<size_t>(b) + 1], where, std::to_string(b), true));
      scan.intensities.emplace_back();
    }
    series.scans.push_back(std::move(scan));
  });
  return series;
}

DepthImage ReadDepthPng(const std::string& path, const DepthIntrinsics& intrinsics) {
  GrayImage image = ReadGrayPng(path);
  if (image.bit_depth != 16)
    throw InputError(path + ": expected a 16-bit single-channel depth PNG, got 8 bits");
  if (image.width != intrinsics.width || image.height != intrinsics.height) {
    throw InputError(path + ": size: expected " + std::to_string(intrinsics.width) + "x" +
                     std::to_string(intrinsics.height) + " (depth_camera), got " +
                     std::to_string(image.width) + "x" + std::to_string(image.height));
  }
  DepthImage depth;
  depth.width = image.width;
  depth.height = image.height;
  depth.values = std::move(image.values);
  return depth;
}

void WritePng16(const std::string& path, int width, int height,
                const std::vector<std::uint16_t>& values) {
  WriteFileAtomically(path, EncodeGrayPng({width, height, 16, values}));
}

void WritePng8(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& values) {
  WriteFileAtomically(path, EncodeGrayPng({width, height, 8, {values.begin(), values.end()}}));
}

std::vector<std::uint8_t> ReadPng8(const std::string& path, int width, int height) {
  const GrayImage image = ReadGrayPng(path);
  if (image.bit_depth != 8) throw InputError(path + ": expected an 8-bit mask PNG");
  if (image.width != width || image.height != height)
    throw InputError(path + ": size: expected the depth image's size");
  return std::vector<std::uint8_t>(image.values.begin(), image.values.end());
}

}  // namespace lkcalib
