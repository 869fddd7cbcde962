#include "lkcalib/import/kinect_toolbox_import.h"

#include <cctype>
#include <filesystem>
#include <map>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/io/jpeg.h"
#include "lkcalib/io/read_file.h"
#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {

namespace fs = std::filesystem;

namespace {

constexpr int kRawWidth = 640, kRawHeight = 480;

// The files of one pose number.
struct PoseFiles {
  std::string depth, color;
};

// NNNN-d.pgm and NNNN-c1.jpg by number; other files are ignored.
std::map<int, PoseFiles> ListPoses(const std::string& folder) {
  std::error_code error;
  if (!fs::is_directory(folder, error))
    throw InputError(folder + ": expected a folder of the toolbox's NNNN-d.pgm and NNNN-c1.jpg");
  std::map<int, PoseFiles> poses;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    size_t digits = 0;
    while (digits < name.size() && std::isdigit(static_cast<unsigned char>(name[digits]))) ++digits;
    if (digits == 0 || digits > 6) continue;
    const std::string rest = name.substr(digits);
    if (rest != "-d.pgm" && rest != "-c1.jpg") continue;
    PoseFiles& files = poses[std::stoi(name.substr(0, digits))];
    (rest == "-d.pgm" ? files.depth : files.color) = entry.path().string();
  }
  if (error) throw InputError(folder + ": cannot list the folder: " + error.message());
  if (poses.empty())
    throw InputError(folder +
                     ": expected the toolbox's NNNN-d.pgm or NNNN-c1.jpg files, found none");
  return poses;
}

// `NNNN-d.pgm: [[u, v], ...]` (the toolbox's depth_plane_poly, as the shared data list them).
std::map<std::string, RegionOfInterest> ReadPolygons(const std::string& path) {
  const YAML::Node root =
      LoadYamlMap(ReadWholeFile(path, "the polygons"), path, "a map NNNN-d.pgm: [[u, v], ...]");
  const YamlContext context(path, "");
  std::map<std::string, RegionOfInterest> polygons;
  for (const auto& entry : root) {
    const std::string name = context.Key(entry.first, "");
    const YAML::Node vertices = entry.second;
    if (!vertices.IsSequence() || vertices.size() < 3)
      context.Fail(name, "at least 3 [u, v] vertices", vertices);
    RegionOfInterest roi;
    for (size_t i = 0; i < vertices.size(); ++i) {
      const std::vector<double> uv =
          context.FiniteVector(vertices[i], name + "[" + std::to_string(i) + "]", 2);
      roi.polygon.push_back({uv[0], uv[1]});
    }
    polygons[name] = roi;
  }
  return polygons;
}

}  // namespace

DepthImage DecodeKinectRawPgm(const std::string& bytes, const std::string& source) {
  // netpbm's PGM: "P5", whitespace, width, height, maxval (each after whitespace and '#'
  // comments to the end of a line), one whitespace byte, then the raster.
  size_t at = 0;
  auto skip = [&] {
    while (at < bytes.size()) {
      if (bytes[at] == '#') {
        while (at < bytes.size() && bytes[at] != '\n' && bytes[at] != '\r') ++at;
      } else if (std::isspace(static_cast<unsigned char>(bytes[at]))) {
        ++at;
      } else {
        break;
      }
    }
  };
  auto number = [&](const char* what) {
    skip();
    const size_t start = at;
    while (at < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[at])) &&
           at - start < 7)
      ++at;
    if (start == at) throw InputError(source + ": PGM header: " + what + ": expected a number");
    return std::stoi(bytes.substr(start, at - start));
  };
  if (bytes.size() < 2 || bytes[0] != 'P' || bytes[1] != '5')
    throw InputError(source + ": PGM header: expected P5 (binary grey), got '" +
                     EscapeNonPrintable(bytes.substr(0, 2)) + "'");
  at = 2;
  const int width = number("width"), height = number("height"), maxval = number("maxval");
  if (width != kRawWidth || height != kRawHeight)
    throw InputError(source + ": PGM size: expected 640 x 480 (libfreenect's raw disparity), got " +
                     std::to_string(width) + " x " + std::to_string(height));
  if (maxval != 2047 && maxval != 2048)
    throw InputError(source + ": PGM maxval: expected 2047 or 2048 (11-bit disparity), got " +
                     std::to_string(maxval));
  if (at >= bytes.size() || !std::isspace(static_cast<unsigned char>(bytes[at])))
    throw InputError(source + ": PGM header: expected one whitespace byte before the raster");
  ++at;
  const size_t count = static_cast<size_t>(width) * height;
  if (bytes.size() - at != 2 * count)
    throw InputError(source + ": PGM raster: expected " + std::to_string(2 * count) +
                     " bytes (two a sample), got " + std::to_string(bytes.size() - at));
  DepthImage raw;
  raw.width = width;
  raw.height = height;
  raw.values.resize(count);
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data()) + at;
  for (size_t i = 0; i < count; ++i) {
    const int value = b[2 * i] << 8 | b[2 * i + 1];
    if (value > 2047)
      throw InputError(source + ": PGM raster: pixel (" + std::to_string(i % width) + ", " +
                       std::to_string(i / width) + "): " + std::to_string(value) +
                       ": expected an 11-bit value, at most 2047");
    raw.values[i] = static_cast<std::uint16_t>(value);
  }
  return raw;
}

DepthUnit NominalKinectUnit() {
  DepthIntrinsics nominal;  // 640 x 480, 575.8157, (314.5, 235.5), b = 0.075
  nominal.raw_offset = 1090;
  DepthUnit unit = DepthUnitOf(nominal);
  unit.source =
      "nominal Kinect v1 (libfreenect and ROS): fx = fy = 575.8157, b = 0.075 m, "
      "raw offset 1090";
  return unit;
}

KinectToolboxImport ImportKinectToolbox(const KinectToolboxImportOptions& options,
                                        const std::string& out) {
  RequireEmptyOutput(out);
  const std::map<int, PoseFiles> files = ListPoses(options.folder);
  const std::map<std::string, RegionOfInterest> polygons =
      options.polygons.empty() ? std::map<std::string, RegionOfInterest>()
                               : ReadPolygons(options.polygons);
  KinectToolboxImport result;
  const DepthUnit unit = options.depth_unit ? *options.depth_unit : NominalKinectUnit();
  if (!options.depth_unit)
    result.note =
        "note: no --depth-unit: raw disparity converted with the nominal Kinect "
        "constants (fx 575.8157, b 0.075 m, offset 1090); the raw files are kept\n";
  if (unit.camera.width != kRawWidth || unit.camera.height != kRawHeight)
    throw InputError(
        options.depth_unit_file + ": camera: expected the raw frames' 640 x 480, got " +
        std::to_string(unit.camera.width) + " x " + std::to_string(unit.camera.height));
  constexpr double kDepthScale = 0.001;
  bool any_depth = false, any_color = false;
  std::array<int, 2> color_size{0, 0};
  std::string first_color;
  for (const auto& [number, pose_files] : files) {
    ImportedPose pose;
    pose.id = number;
    if (!pose_files.depth.empty()) {
      DepthImage raw = DecodeKinectRawPgm(ReadWholeFile(pose_files.depth, "the raw disparity"),
                                          pose_files.depth);
      pose.depth = unit.DepthFromRaw(raw, kDepthScale);
      pose.raw_depth = std::move(raw);
      any_depth = true;
      const auto polygon = polygons.find(fs::path(pose_files.depth).filename().string());
      if (polygon != polygons.end()) pose.roi = polygon->second;
    }
    if (!pose_files.color.empty()) {
      ColorImage color = ReadColorJpeg(pose_files.color);
      if (!any_color) {
        color_size = {color.width, color.height};
        first_color = pose_files.color;
      } else if (color.width != color_size[0] || color.height != color_size[1]) {
        throw InputError(pose_files.color + ": image size " + std::to_string(color.width) + " x " +
                         std::to_string(color.height) + ": expected " +
                         std::to_string(color_size[0]) + " x " + std::to_string(color_size[1]) +
                         " as " + first_color + " (one camera, one size)");
      }
      pose.color = std::move(color);
      any_color = true;
    }
    result.poses.push_back(std::move(pose));
  }
  for (const auto& [name, roi] : polygons) {
    (void)roi;
    bool used = false;
    for (const auto& [number, pose_files] : files)
      used |= fs::path(pose_files.depth).filename().string() == name;
    if (!used)
      result.note += "note: " + options.polygons + ": " + name + ": no such raw frame, left out\n";
  }
  Dataset& header = result.dataset;
  header.source =
      "imported: Kinect calibration toolbox folder " + options.folder +
      "; depth unit: " + (options.depth_unit_file.empty() ? unit.source : options.depth_unit_file);
  if (any_depth) header.AddStream("depth", StreamKind::kDepth).depth = unit.Intrinsics(kDepthScale);
  if (any_color) {
    DatasetStream& color = header.AddStream("color", StreamKind::kColor);
    if (options.color_intrinsics) {
      color.camera = *options.color_intrinsics;
      if (color.camera.width != color_size[0] || color.camera.height != color_size[1])
        throw InputError("--color-intrinsics: image size " + std::to_string(color.camera.width) +
                         " x " + std::to_string(color.camera.height) + ": expected the images' " +
                         std::to_string(color_size[0]) + " x " + std::to_string(color_size[1]));
    } else {
      color.camera.width = color_size[0];
      color.camera.height = color_size[1];
      color.intrinsics_known = false;
    }
  }
  result.dataset = WriteImportedDataset(out, header, result.poses, any_depth ? &unit : nullptr);
  return result;
}

}  // namespace lkcalib
