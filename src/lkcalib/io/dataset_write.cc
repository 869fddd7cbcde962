// The dataset manifest written (lkcalib-dataset/2, datasets/README.md): the writer half of
// io/dataset.h; ReadDataset (dataset.cc) reads back every key written here.
#include <ostream>
#include <sstream>

#include "lkcalib/common/format.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/dataset.h"
#include "lkcalib/io/geometry_yaml.h"

namespace lkcalib {
namespace {

void FormatPinhole(const PinholeCamera& c, std::ostream& out) {
  out << "width: " << c.width << ", height: " << c.height << ", fx: " << RoundTrip(c.fx)
      << ", fy: " << RoundTrip(c.fy) << ", cx: " << RoundTrip(c.cx) << ", cy: " << RoundTrip(c.cy);
}

std::string FormatStream(const DatasetStream& stream) {
  std::ostringstream out;
  out << "{kind: " << ToString(stream.kind) << ", ";
  if (stream.kind == StreamKind::kDepth) {
    const DepthIntrinsics& d = stream.depth;
    FormatPinhole(d, out);
    if (d.distortion != LensDistortion::kNone) out << FormatLensDistortionKeys(d);
    out << ", baseline: " << RoundTrip(d.baseline) << ", depth_scale: " << RoundTrip(d.depth_scale);
    if (d.raw_offset > 0) out << ", raw_offset: " << RoundTrip(d.raw_offset);
    if (!stream.depth_unit.empty()) out << ", depth_unit: " << stream.depth_unit;
    out << "}   # PNG value x depth_scale = m";
  } else if (stream.kind == StreamKind::kLaser) {
    const LaserGeometry& l = stream.laser;
    out << "angle_min: " << RoundTrip(l.angle_min)
        << ", angle_increment: " << RoundTrip(l.angle_increment) << ", beams: " << l.beams
        << ", range_min: " << RoundTrip(l.range_min) << ", range_max: " << RoundTrip(l.range_max)
        << "}   # rad, m";
  } else {
    const PinholeCamera& c = stream.camera;
    if (!stream.intrinsics_known) {
      out << "width: " << c.width << ", height: " << c.height
          << "}   # pixels; no intrinsics: lkcalib camera-intrinsics";
      return out.str();
    }
    FormatPinhole(c, out);
    out << FormatLensDistortionKeys(c);
    out << "}   # pixels";
  }
  return out.str();
}

void FormatFileMap(const char* key, const std::map<std::string, std::string>& files,
                   const Dataset& dataset, std::ostream& out) {
  if (files.empty()) return;
  out << "    " << key << ": {";
  bool first = true;
  for (const DatasetStream& stream : dataset.streams) {  // in the streams' order
    const auto found = files.find(stream.name);
    if (found == files.end()) continue;
    out << (first ? "" : ", ") << stream.name << ": " << found->second;
    first = false;
  }
  out << "}\n";
}

}  // namespace

std::string FormatManifest(const Dataset& dataset) {
  std::ostringstream out;
  out << "format: " << kDatasetFormat << "\n";
  if (!dataset.source.empty()) out << "source: \"" << dataset.source << "\"\n";
  out << "streams:\n";
  for (const DatasetStream& stream : dataset.streams) {  // in their order, as the file maps
    out << "  " << stream.name << ": " << FormatStream(stream) << "\n";
  }
  if (dataset.depth_from_laser) {
    out << "ground_truth:\n  depth_from_laser: " << FormatTransform(*dataset.depth_from_laser)
        << "\n";
    if (dataset.camera_from_depth) {
      out << "  camera_from_depth: " << FormatTransform(*dataset.camera_from_depth) << "\n";
      out << "  camera_from_laser: " << FormatTransform(*dataset.CameraFromLaser())
          << "   # their composition\n";
    }
  }
  if (dataset.target_size) {
    out << "target_size: [" << RoundTrip((*dataset.target_size)[0]) << ", "
        << RoundTrip((*dataset.target_size)[1]) << "]   # the target's width, height, m\n";
  }
  out << "poses:\n";
  for (const DatasetPose& pose : dataset.poses) {
    out << "  - id: " << pose.id << "\n";
    FormatFileMap("files", pose.files, dataset, out);
    FormatFileMap("raw", pose.raw, dataset, out);
    if (pose.accelerometer) {
      const auto& a = *pose.accelerometer;
      out << "    accelerometer: [" << RoundTrip(a[0]) << ", " << RoundTrip(a[1]) << ", "
          << RoundTrip(a[2]) << "]   # m/s^2, libfreenect's axes\n";
    }
    if (pose.roi && pose.roi->box) {
      const auto& b = *pose.roi->box;
      out << "    roi: {box: [" << b[0] << ", " << b[1] << ", " << b[2] << ", " << b[3] << "]}\n";
    } else if (pose.roi) {
      out << "    roi: {polygon: [";
      for (size_t i = 0; i < pose.roi->polygon.size(); ++i) {
        out << (i ? ", " : "") << "[" << RoundTrip(pose.roi->polygon[i][0]) << ", "
            << RoundTrip(pose.roi->polygon[i][1]) << "]";
      }
      out << "]}\n";
    }
    if (pose.laser_beams)
      out << "    laser_beams: [" << (*pose.laser_beams)[0] << ", " << (*pose.laser_beams)[1]
          << "]\n";
    if (pose.ground_truth) {
      const PoseGroundTruth& gt = *pose.ground_truth;
      out << "    ground_truth:\n      plane: " << FormatPlane(gt.plane_in_depth) << "\n";
      if (!gt.mask.empty()) out << "      mask: " << gt.mask << "\n";
      out << "      laser_beams: [" << gt.laser_beams[0] << ", " << gt.laser_beams[1] << "]\n";
      if (!gt.obstacle_ranges.empty())
        out << "      obstacle_ranges: " << gt.obstacle_ranges << "\n";
    }
  }
  return out.str();
}

void WriteManifest(const Dataset& dataset) {
  WriteFileAtomically(dataset.Path("dataset.yaml"), FormatManifest(dataset));
}

}  // namespace lkcalib
