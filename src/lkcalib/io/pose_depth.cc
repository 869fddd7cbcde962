#include "lkcalib/io/pose_depth.h"

#include "lkcalib/common/error.h"

namespace lkcalib {

DepthImage ReadPoseDepth(const Dataset& dataset, const DatasetPose& pose,
                         const DepthIntrinsics& intrinsics, const DepthUnit* unit) {
  if (!unit) return ReadDepthPng(dataset.Path(dataset.DepthFile(pose)), intrinsics);
  const DatasetStream& stream = dataset.Depth();
  const auto raw = pose.raw.find(stream.name);
  if (raw == pose.raw.end())
    throw InputError(dataset.Path("dataset.yaml") + ": pose " + std::to_string(pose.id) +
                     ": raw: expected the depth stream's raw disparity file to convert with the "
                     "depth unit, there is none");
  return unit->DepthFromRaw(ReadDepthPng(dataset.Path(raw->second), intrinsics),
                            intrinsics.depth_scale);
}

}  // namespace lkcalib
