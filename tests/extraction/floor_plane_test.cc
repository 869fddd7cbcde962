// FitFloorPlane on the analytic room of the fusion tests (floor 0.3 m below the laser, a
// wall, an apron): the floor's height and tilt in the laser frame as the calibration sees
// them, and nothing when no floor is in view.
#include "lkcalib/extraction/floor_plane.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "fusion/room_scene.h"

namespace lkcalib {
namespace {

TEST(FitFloorPlane, FindsTheFloorBelowTheLaserAndItsTiltUnderAWrongCalibration) {
  const DepthIntrinsics k;
  const DepthImage depth = fusion_test::RenderRoom(k);
  const RigidTransform truth = fusion_test::RoomDepthFromLaser();
  const std::optional<FloorFit> floor = FitFloorPlane(depth, k, truth);
  ASSERT_TRUE(floor);
  // The inliers' least squares take in the foot of the wall (within the 2 cm threshold):
  // a few mm and a tenth of a degree, against a clearance of 5 cm.
  EXPECT_NEAR(floor->plane_in_laser.distance, -0.3, 0.005);
  EXPECT_LT(floor->tilt_deg, 0.2);
  EXPECT_GT(floor->num_inliers, 1000);
  // A calibration pitched by 2 deg about the laser's y: the floor it sees tilts by 2 deg.
  RigidTransform pitched = truth;
  pitched.rotation =
      truth.rotation * Eigen::AngleAxisd(2.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()).matrix();
  const std::optional<FloorFit> tilted = FitFloorPlane(depth, k, pitched);
  ASSERT_TRUE(tilted);
  EXPECT_NEAR(tilted->tilt_deg, 2.0, 0.2);
  // No floor in view (only what is above the scan plane kept): nothing.
  DepthImage upper = depth;
  for (int v = k.height / 2; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) upper.values[static_cast<size_t>(v) * k.width + u] = 0;
  }
  EXPECT_FALSE(FitFloorPlane(upper, k, truth));
}

}  // namespace
}  // namespace lkcalib
