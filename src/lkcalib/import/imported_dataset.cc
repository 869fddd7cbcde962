#include "lkcalib/import/imported_dataset.h"

#include <cstdio>
#include <filesystem>

#include "lkcalib/common/error.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/depth_unit_file.h"
#include "lkcalib/io/png.h"

namespace lkcalib {

namespace fs = std::filesystem;

void RequireEmptyOutput(const std::string& out) {
  std::error_code error;
  if (fs::exists(out, error) && !(fs::is_directory(out, error) && fs::is_empty(out, error)))
    throw InputError(out +
                     ": output folder: expected a new or empty folder (an import never "
                     "writes over a dataset)");
}

Dataset WriteImportedDataset(const std::string& out, Dataset header,
                             const std::vector<ImportedPose>& poses, const DepthUnit* depth_unit) {
  RequireEmptyOutput(out);
  if (poses.empty()) throw InputError(out + ": poses: the input gave no pose to write");
  header.folder = out;
  header.poses.clear();
  const DatasetStream* depth = header.Find(StreamKind::kDepth);
  const DatasetStream* color = header.Find(StreamKind::kColor);
  const DatasetStream* laser = header.Find(StreamKind::kLaser);
  if (depth) fs::create_directories(fs::path(out) / "depth");
  if (color) fs::create_directories(fs::path(out) / "color");
  if (laser) fs::create_directories(fs::path(out) / "laser");
  for (size_t i = 0; i < poses.size(); ++i) {
    const ImportedPose& pose = poses[i];
    if (!pose.depth && !pose.color && !pose.laser)
      throw InputError(out + ": pose " + std::to_string(i) +
                       ": expected a depth frame, a colour frame or a laser scan");
    DatasetPose entry;
    entry.id = pose.id >= 0 ? pose.id : static_cast<int>(i);
    char name[32];
    std::snprintf(name, sizeof(name), "%03d", entry.id);
    if (pose.depth) {
      const std::string& file = entry.files[header.Depth().name] =
          std::string("depth/") + name + ".png";
      WritePng16(header.Path(file), pose.depth->width, pose.depth->height, pose.depth->values);
      if (pose.raw_depth) {
        const std::string& raw = entry.raw[header.Depth().name] =
            std::string("depth/") + name + "_raw.png";
        WritePng16(header.Path(raw), pose.raw_depth->width, pose.raw_depth->height,
                   pose.raw_depth->values);
      }
    }
    entry.roi = pose.roi;
    if (pose.color && color) {
      const std::string& file = entry.files[color->name] = std::string("color/") + name + ".png";
      WriteFileAtomically(header.Path(file),
                          EncodeRgbPng(pose.color->width, pose.color->height, pose.color->rgb));
    }
    if (pose.laser) {
      const std::string& file = entry.files[header.Laser().name] =
          std::string("laser/") + name + ".csv";
      WriteFileAtomically(header.Path(file), FormatLaserCsv(*pose.laser));
      if (!pose.all_scans.scans.empty()) {
        const std::string& raw = entry.raw[header.Laser().name] =
            std::string("laser/") + name + "_scans.csv";
        WriteFileAtomically(header.Path(raw), FormatLaserScansCsv(pose.all_scans));
      }
    }
    header.poses.push_back(entry);
  }
  if (depth_unit && depth) {
    WriteDepthUnit(header.Path("depth_unit.yaml"), *depth_unit);
    for (DatasetStream& stream : header.streams)
      if (stream.kind == StreamKind::kDepth) stream.depth_unit = "depth_unit.yaml";
  }
  WriteManifest(header);
  return header;
}

}  // namespace lkcalib
