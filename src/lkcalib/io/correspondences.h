// The correspondence file `lkcalib-correspondences/1` (design.md): per pose, the target
// plane in the depth (or camera) frame and the laser points on the target, the input of
// the paper's Eq. (4). Read strictly: every problem is an InputError naming the file,
// the pose id and the field.
#pragma once

#include <string>
#include <vector>

#include "lkcalib/calib/types.h"

namespace lkcalib {

struct CorrespondenceSet {
  std::string frame_plane = "depth";  // the frame the planes are in: depth or camera
  std::vector<PoseObservation> poses;
};

inline constexpr char kCorrespondenceFormat[] = "lkcalib-correspondences/1";
// |n| must be within this of 1 in the file; it is then normalised exactly.
inline constexpr double kNormalTolerance = 1e-3;

CorrespondenceSet ReadCorrespondences(const std::string& path);
CorrespondenceSet ParseCorrespondences(const std::string& text, const std::string& source);

// YAML text with every number printed to round-trip exactly.
std::string FormatCorrespondences(const CorrespondenceSet& set);
void WriteCorrespondences(const std::string& path, const CorrespondenceSet& set);

}  // namespace lkcalib
