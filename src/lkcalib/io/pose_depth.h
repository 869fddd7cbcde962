// A dataset pose's depth frame as every stage that reads one takes it (extract, fuse): the
// stored depth PNG, or with a depth unit (sensor/depth_unit.h, `--depth-unit FILE`) the pose's
// raw disparity converted through it (datasets/README.md, "The depth unit").
#pragma once

#include "lkcalib/io/dataset.h"
#include "lkcalib/sensor/depth_unit.h"

namespace lkcalib {

// `intrinsics` are the stream's, or the unit's (DepthUnit::Intrinsics) when `unit` is given:
// its image size is then the raw frame's. InputError naming the manifest and the pose when
// the unit is given and the pose has no raw file.
DepthImage ReadPoseDepth(const Dataset& dataset, const DatasetPose& pose,
                         const DepthIntrinsics& intrinsics, const DepthUnit* unit);

}  // namespace lkcalib
