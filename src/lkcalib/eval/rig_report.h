// What `lkcalib rig` writes: the file `lkcalib-rig/1` (docs/design.md) with the joint links
// at the top level as `<link>: {R, t}` (what every reader of a named transform takes, e.g.
// a later run's given link), each link's joint and separate estimates with their
// covariances, the blocks' sigmas, the loop, the given links' tests, the pose checks and
// the verdict (calib/rig.h); and the report people read.
#pragma once

#include <string>

#include "lkcalib/calib/rig.h"

namespace lkcalib {

inline constexpr char kRigFormat[] = "lkcalib-rig/1";

// Every number round-trips.
std::string FormatRigYaml(const RigSolution& solution, const std::string& depth_file,
                          const std::string& color_file);

// The links' 1-sigmas, the loop, the given links, the poses that disagree, the verdict.
std::string FormatRigReport(const RigSolution& solution);

}  // namespace lkcalib
