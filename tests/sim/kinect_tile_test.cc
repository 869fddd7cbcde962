// The Kinect tile's AVX-512 path (sim/kinect_tile_avx512.cc) against the portable one:
// the same bits on the paper's capture and on the cluttered room (furniture, a grazing
// table top, a panel on a stand: many edges for the edge mode's test), in every jitter
// mode, with a unit's own focal length and offset, with the raw and mask outputs, a region
// only, and a frame whose size is not a multiple of the tile (its border tiles portable).
#include "sim/kinect_tile.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <string>
#include <vector>

#include "sim/depth_rays.h"
#include "sim/kinect_model.h"
#include "sim/sim_test_util.h"

namespace lkcalib::sim {
namespace {

struct Variant {
  std::string name;
  void (*change)(DepthCameraConfig*);
};

const std::vector<Variant>& Variants() {
  static const std::vector<Variant> variants = {
      {"edge jitter (default)", [](DepthCameraConfig*) {}},
      {"ray jitter", [](DepthCameraConfig* c) { c->lateral_jitter_mode = "ray"; }},
      {"no jitter", [](DepthCameraConfig* c) { c->lateral_jitter_px = 0.0; }},
      {"unit's own focal and offset",
       [](DepthCameraConfig* c) {
         c->unit_fx = 583.1;
         c->unit_fy = 579.4;
         c->unit_disparity_offset_px = 0.27;
       }},
      {"638 x 477", [](DepthCameraConfig* c) {
         c->width = 638;
         c->height = 477;
       }}};
  return variants;
}

DepthFrame Render(const Scene& scene, const RigidTransform& world_from_depth,
                  const DepthCameraConfig& camera, const DepthOutputs& outputs, bool portable) {
  if (portable) {
    setenv("LKCALIB_SIM_PORTABLE", "1", 1);
  } else {
    unsetenv("LKCALIB_SIM_PORTABLE");
  }
  DepthFrame frame;
  RenderDepthFrame(scene, world_from_depth, camera, 11, 5, 1, &frame, outputs);
  unsetenv("LKCALIB_SIM_PORTABLE");
  return frame;
}

TEST(KinectTile, TheAvx512TilesGiveThePortableBits) {
  if (!internal::UseAvx512Tiles()) {
    GTEST_SKIP() << "this CPU has no AVX-512F: only the portable tiles run here";
  }
  int compared = 0, valid = 0;
  for (const std::string config_file :
       {"experiments/sim/paper_chessboard.yaml", "experiments/sim/cluttered_room.yaml"}) {
    const SimulationConfig config = ReadSimulationConfig(SourcePath(config_file));
    const std::vector<RigidTransform> targets = SampleCaptureTargets(config);
    const RigidTransform world_from_depth = config.rig.depth_from_laser.Inverse();
    for (int j = 0; j < 4; ++j) {
      Scene scene;
      BuildCalibrationScene(config, targets[j], &scene);
      for (const Variant& variant : Variants()) {
        DepthCameraConfig camera = config.depth_camera;
        variant.change(&camera);
        DepthOutputs everything;  // depth, raw disparity, target mask
        DepthOutputs region;
        region.raw_disparity = false;
        region.region = std::array<int, 4>{101, 57, 422, 390};
        for (const DepthOutputs& outputs : {everything, region}) {
          const DepthFrame wide = Render(scene, world_from_depth, camera, outputs, false);
          const DepthFrame portable = Render(scene, world_from_depth, camera, outputs, true);
          const std::string what = config_file + ", pose " + std::to_string(j) + ", " +
                                   variant.name + (outputs.region ? ", region" : "");
          ASSERT_EQ(wide.depth_mm, portable.depth_mm) << what;
          ASSERT_EQ(wide.raw_disparity, portable.raw_disparity) << what;
          ASSERT_EQ(wide.target_mask, portable.target_mask) << what;
          for (std::uint16_t mm : wide.depth_mm) valid += mm != 0;
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 2 * 4 * 5 * 2);
  EXPECT_GT(valid, 40 * 50000);  // frames with content, not empty ones
}

TEST(KinectTile, TheBareRaysAreThePortableOnes) {
  if (!internal::UseAvx512Tiles()) {
    GTEST_SKIP() << "this CPU has no AVX-512F: only the portable tiles run here";
  }
  const SimulationConfig config =
      ReadSimulationConfig(SourcePath("experiments/sim/paper_chessboard.yaml"));
  Scene scene;
  BuildCalibrationScene(config, SampleCaptureTargets(config)[0], &scene);
  const RigidTransform world_from_depth = config.rig.depth_from_laser.Inverse();
  std::vector<float> wide, portable;
  CastBareDepthRays(scene, world_from_depth, config.depth_camera, &wide);
  setenv("LKCALIB_SIM_PORTABLE", "1", 1);
  CastBareDepthRays(scene, world_from_depth, config.depth_camera, &portable);
  unsetenv("LKCALIB_SIM_PORTABLE");
  ASSERT_EQ(wide.size(), portable.size());
  int hits = 0;
  for (size_t i = 0; i < wide.size(); ++i) {
    ASSERT_EQ(wide[i], portable[i]) << "pixel " << i;  // inf == inf for misses
    hits += std::isfinite(wide[i]) ? 1 : 0;
  }
  EXPECT_GT(hits, 200000);
}

}  // namespace
}  // namespace lkcalib::sim
