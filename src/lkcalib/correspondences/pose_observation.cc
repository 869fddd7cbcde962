#include "lkcalib/correspondences/pose_observation.h"

#include <algorithm>

namespace lkcalib {

std::vector<PoseObservation> SelectPoses(const std::vector<PoseObservation>& observations,
                                         const std::vector<int>& ids) {
  std::vector<PoseObservation> selected;
  for (const PoseObservation& pose : observations) {
    if (std::find(ids.begin(), ids.end(), pose.id) != ids.end()) selected.push_back(pose);
  }
  return selected;
}

}  // namespace lkcalib
