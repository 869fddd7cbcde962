// The simulator's side of the one pose sampler (sim/synthetic/target_pose_sampler.h):
// its target and Kinect configs reduced to the board and the view the sampler needs.
#pragma once

#include <cstdint>
#include <vector>

#include "lkcalib/synthetic/synthetic_correspondences.h"
#include "lkcalib/synthetic/target_pose_sampler.h"
#include "sim/kinect_model.h"
#include "sim/targets.h"

namespace lkcalib::sim {

using lkcalib::PoseSamplerConfig;

// The paper's rig by default.
struct RigPlacement : lkcalib::RigPlacement {
  RigPlacement() { depth_from_laser = PaperRigDepthFromLaser(); }
};

inline std::vector<RigidTransform> SampleTargetPoses(int count, const PoseSamplerConfig& config,
                                                     const TargetConfig& target,
                                                     const RigPlacement& rig,
                                                     const DepthCameraConfig& camera,
                                                     std::uint64_t seed) {
  BoardGeometry board;
  board.width = target.width;
  board.height = target.height;
  board.band_bottom = BandBottom(target);
  board.band_top = BandTop(target);
  board.anchor_t = target.pattern == "modified" ? target.band_centre : 0.5 * target.height;
  DepthView view;
  static_cast<PinholeCamera&>(view) = camera;
  view.min_range = camera.min_range;
  view.max_range = camera.max_range;
  return lkcalib::SampleTargetPoses(count, config, board, rig, view, seed);
}

}  // namespace lkcalib::sim
