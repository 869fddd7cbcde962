#include "lkcalib/io/correspondences.h"

#include <gtest/gtest.h>

#include "lkcalib/common/error.h"
#include "lkcalib/synthetic/synthetic_correspondences.h"
#include "testing/errors.h"

namespace lkcalib {
namespace {

const char kValid[] = R"(format: lkcalib-correspondences/1
units: m
frame_plane: depth
poses:
  - id: 0
    plane: {normal: [0, 0, 1], distance: 2.0}
    laser_points: [[1.0, 0.1], [1.0, -0.1]]
  - id: 7
    plane: {normal: [0.6, 0, -0.8], distance: -1.5}
    laser_points: [[2.0, 0.3], [2.1, 0.2], [2.2, 0.1]]
)";

std::string ErrorOf(const std::string& text) {
  return testing::InputErrorOf([&] { ParseCorrespondences(text, "c.yaml"); });
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ParseCorrespondences, ReadsAValidFileAndCanonicalisesPlanes) {
  const CorrespondenceSet set = ParseCorrespondences(kValid, "c.yaml");
  ASSERT_EQ(set.poses.size(), 2u);
  EXPECT_EQ(set.poses[1].id, 7);
  EXPECT_EQ(set.poses[1].points_in_laser.size(), 3u);
  // d < 0 in the file: same plane with n flipped.
  EXPECT_DOUBLE_EQ(set.poses[1].plane_in_camera.distance, 1.5);
  EXPECT_DOUBLE_EQ(set.poses[1].plane_in_camera.normal.x(), -0.6);
}

// A capture without a laser writes its planes alone (laser_points: []): read only when asked
// for, and every other consumer's error says what such a file is for.
TEST(ParseCorrespondences, PlanesOnlyPosesOnlyWhenAskedFor) {
  const std::string text =
      Replace(kValid, "laser_points: [[1.0, 0.1], [1.0, -0.1]]", "laser_points: []");
  const CorrespondenceSet set = ParseCorrespondences(text, "c.yaml", /*planes_only=*/true);
  ASSERT_EQ(set.poses.size(), 2u);
  EXPECT_TRUE(set.poses[0].points_in_laser.empty());
  EXPECT_EQ(ParseCorrespondences(FormatCorrespondences(set), "again.yaml", true).poses.size(), 2u);
  EXPECT_NE(ErrorOf(text).find("pose 0: laser_points: expected at least 2 points on the target "
                               "(an empty list is a planes-only file"),
            std::string::npos)
      << ErrorOf(text);
  const std::string one =
      Replace(kValid, "laser_points: [[1.0, 0.1], [1.0, -0.1]]", "laser_points: [[1.0, 0.1]]");
  EXPECT_NE(testing::InputErrorOf([&] {
              ParseCorrespondences(one, "c.yaml", true);
            }).find("no point (a planes-only pose) or at least 2"),
            std::string::npos);
}

// Without camera_from_depth, a colour camera's planes stay in its frame: a camera-laser
// calibration (camera_from_laser), written back as it was read.
TEST(ParseCorrespondences, CameraFramePlanesWithoutCameraFromDepthStayInTheCamera) {
  const std::string camera = Replace(kValid, "frame_plane: depth", "frame_plane: camera");
  const CorrespondenceSet set = ParseCorrespondences(camera, "c.yaml");
  EXPECT_EQ(set.CameraFrame(), "camera");
  EXPECT_EQ(set.TransformName(), "camera_from_laser");
  EXPECT_FALSE(set.camera_from_depth.has_value());
  EXPECT_DOUBLE_EQ(set.poses[1].plane_in_camera.distance, 1.5);  // canonical, not moved
  EXPECT_DOUBLE_EQ(set.poses[1].plane_in_camera.normal.x(), -0.6);
  const std::string written = FormatCorrespondences(set);
  EXPECT_NE(written.find("frame_plane: camera\n"), std::string::npos) << written;
  const CorrespondenceSet again = ParseCorrespondences(written, "again.yaml");
  EXPECT_EQ(again.CameraFrame(), "camera");
  EXPECT_EQ(again.poses[1].plane_in_camera.normal, set.poses[1].plane_in_camera.normal);
  // A depth camera's intrinsics describe planes in the depth frame only.
  const std::string with_depth_block = Replace(
      camera, "poses:",
      "depth_camera: {fx: 575.8, fy: 575.8, cx: 314.5, cy: 235.5, baseline: 0.075}\nposes:");
  EXPECT_NE(ErrorOf(with_depth_block).find("c.yaml: depth_camera: only with planes in the depth"),
            std::string::npos)
      << ErrorOf(with_depth_block);
}

TEST(ParseCorrespondences, CameraFramePlanesWithCameraFromDepthAreMappedIntoDepth) {
  const std::string camera = Replace(kValid, "frame_plane: depth", "frame_plane: camera");
  // The camera 0.1 m to the right of the depth camera (p_camera = p_depth - [0.1, 0, 0]),
  // turned 90 deg about z: a plane z = 2 in the camera is z = 2 in depth too, a plane
  // x_camera = 1 is y_depth = ... worked through by the map (R^T n, d - n . t).
  const std::string mapped = Replace(
      camera,
      "poses:", "camera_from_depth: {R: [0, 1, 0, -1, 0, 0, 0, 0, 1], t: [-0.1, 0, 0]}\nposes:");
  const CorrespondenceSet set = ParseCorrespondences(mapped, "c.yaml");
  EXPECT_EQ(set.frame_plane, "camera");
  EXPECT_EQ(set.CameraFrame(), "depth");
  // Pose 0: n_c = (0, 0, 1), d_c = 2 -> n_d = R^T n_c = (0, 0, 1), d_d = 2 - n_c . t = 2.
  EXPECT_TRUE(set.poses[0].plane_in_camera.normal.isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_DOUBLE_EQ(set.poses[0].plane_in_camera.distance, 2.0);
  // Pose 7: n_c = (0.6, 0, -0.8), d_c = -1.5, canonical (-0.6, 0, 0.8), 1.5 in the camera;
  // n_d = R^T n_c = (0, -0.6, 0.8), d_d = 1.5 - (-0.6)(-0.1) = 1.44.
  EXPECT_TRUE(set.poses[1].plane_in_camera.normal.isApprox(Eigen::Vector3d(0, -0.6, 0.8), 1e-12))
      << set.poses[1].plane_in_camera.normal.transpose();
  EXPECT_NEAR(set.poses[1].plane_in_camera.distance, 1.44, 1e-12);
  // Written back, the planes are in the depth frame.
  EXPECT_NE(FormatCorrespondences(set).find("frame_plane: depth"), std::string::npos);
  const std::string stray = Replace(
      kValid,
      "poses:", "camera_from_depth: {R: [1, 0, 0, 0, 1, 0, 0, 0, 1], t: [0, 0, 0]}\nposes:");
  EXPECT_NE(ErrorOf(stray).find("camera_from_depth: only meaningful with frame_plane: camera"),
            std::string::npos);
}

TEST(ParseCorrespondences, APlaneCovarianceRoundTripsAndFollowsTheMapIntoDepth) {
  CorrespondenceSet set = ParseCorrespondences(kValid, "c.yaml");
  Eigen::Matrix4d c = Eigen::Matrix4d::Zero();
  c.diagonal() << 1e-6, 2e-6, 0.0, 4e-6;
  c(0, 3) = c(3, 0) = 5e-7;
  set.poses[0].plane_covariance = c;
  set.frame_plane = "camera";
  const std::string text = FormatCorrespondences(set);
  const CorrespondenceSet again = ParseCorrespondences(text, "c.yaml");
  ASSERT_TRUE(again.poses[0].plane_covariance.has_value());
  EXPECT_EQ(*again.poses[0].plane_covariance, c);
  EXPECT_FALSE(again.poses[1].plane_covariance.has_value());
  // Mapped into depth by (R^T n, d - n . t): the distance's variance takes the normal's
  // along t (here t = [-0.1, 0, 0], so d' = d + 0.1 nx: 4e-6 + 0.01 1e-6 + 2 (0.1) 5e-7).
  const CorrespondenceSet mapped = ParseCorrespondences(
      Replace(text, "poses:",
              "camera_from_depth: {R: [0, 1, 0, -1, 0, 0, 0, 0, 1], t: [-0.1, 0, 0]}\nposes:"),
      "c.yaml");
  EXPECT_NEAR((*mapped.poses[0].plane_covariance)(3, 3), 4e-6 + 1e-8 + 1e-7, 1e-15);
  const std::string bad = Replace(text, "plane_covariance: [", "plane_covariance: [1, ");
  EXPECT_NE(ErrorOf(bad).find("pose 0: plane_covariance: expected a list of 16 finite numbers"),
            std::string::npos)
      << ErrorOf(bad);
}

TEST(ParseCorrespondences, RoundTripsExactly) {
  SyntheticOptions options;
  options.range_noise = 0.01;
  options.num_poses = 6;
  CorrespondenceSet set;
  set.poses = GenerateSyntheticCorrespondences(options).observations;
  const std::string text = FormatCorrespondences(set);
  const CorrespondenceSet back = ParseCorrespondences(text, "c.yaml");
  ASSERT_EQ(back.poses.size(), set.poses.size());
  for (size_t j = 0; j < set.poses.size(); ++j) {
    EXPECT_EQ(back.poses[j].points_in_laser, set.poses[j].points_in_laser);
    EXPECT_NEAR(back.poses[j].plane_in_camera.distance, set.poses[j].plane_in_camera.distance,
                1e-15);
  }
  EXPECT_EQ(FormatCorrespondences(back), text);
}

TEST(ParseCorrespondences, MalformedFilesNameFilePoseAndField) {
  struct Case {
    std::string text;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {Replace(kValid, "format: lkcalib-correspondences/1\n", ""), "c.yaml: format: missing key"},
      {Replace(kValid, "lkcalib-correspondences/1", "lkcalib-correspondences/9"),
       "c.yaml: format: expected 'lkcalib-correspondences/1'"},
      {Replace(kValid, "distance: 2.0", "distance: .nan"),
       "c.yaml: pose 0: plane.distance: expected a finite number"},
      {Replace(kValid, "distance: 2.0", "distance: two"),
       "c.yaml: pose 0: plane.distance: expected a number"},
      {Replace(kValid, "[1.0, 0.1]", "[.inf, 0.1]"),
       "c.yaml: pose 0: laser_points[0][0]: expected a finite number"},
      {Replace(kValid, "[1.0, 0.1]", "[1.0]"),
       "c.yaml: pose 0: laser_points[0]: expected a list of 2"},
      {Replace(kValid, "normal: [0, 0, 1]", "normal: [0, 0, 1.01]"),
       "c.yaml: pose 0: plane.normal: expected a unit vector"},
      {Replace(kValid, "normal: [0, 0, 1]", "normal: [0, 1]"),
       "c.yaml: pose 0: plane.normal: expected a list of 3"},
      {Replace(kValid, "laser_points: [[1.0, 0.1], [1.0, -0.1]]", "laser_points: [[1.0, 0.1]]"),
       "c.yaml: pose 0: laser_points: expected at least 2 points"},
      {Replace(kValid, "    plane: {normal: [0, 0, 1], distance: 2.0}\n", ""),
       "c.yaml: pose 0: plane: missing key"},
      {Replace(kValid, "id: 7", "id: 0"), "c.yaml: pose 0: id: expected unique pose ids"},
      {Replace(kValid, "id: 7", "id: seven"), "c.yaml: poses[1]: id: expected an integer"},
      {Replace(kValid, "units: m", "units: mm"), "c.yaml: units: expected 'm'"},
      {Replace(kValid, "frame_plane: depth", "frame_plane: world"),
       "c.yaml: frame_plane: expected 'depth' or 'camera'"},
      {Replace(kValid, "poses:", "poses: 3\nposes_old:"), "c.yaml: poses_old: unknown key"},
      {Replace(kValid, "units: m", "units: m\n? [a, b]\n: 3"),
       "c.yaml: document: expected keys that are words"},
      {Replace(kValid, "units: m", "units: m\ndepth_camera: {fx: 575.8, fy: 575.8, cx: 320}"),
       "c.yaml: depth_camera.cy: missing key 'cy'"},
      {Replace(kValid, "units: m",
               "units: m\ndepth_camera: {fx: 575.8, fy: 575.8, cx: 320, cy: 240, baseline: 0}"),
       "c.yaml: depth_camera.baseline: expected > 0"},
      {"format: [unclosed", "c.yaml: line 1: YAML syntax error"},
      {"", "c.yaml: document: expected a map"},
  };
  for (const Case& c : cases) {
    const std::string error = ErrorOf(c.text);
    EXPECT_EQ(error.rfind(c.expected, 0), 0u) << "got: " << error << "\nexpected: " << c.expected;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

TEST(ReadCorrespondences, MissingFileIsAnInputError) {
  EXPECT_THROW(ReadCorrespondences("/nonexistent/c.yaml"), InputError);
}

TEST(ParseCorrespondences, TheDepthCameraBlockRoundTripsAndIsCheckedFieldByField) {
  const std::string with_camera =
      Replace(kValid, "frame_plane: depth\n",
              "frame_plane: depth\ndepth_camera: {fx: 575.8157, fy: 575.8157, cx: 314.5, cy: "
              "235.5, baseline: 0.075}\n");
  const CorrespondenceSet set = ParseCorrespondences(with_camera, "c.yaml");
  ASSERT_TRUE(set.depth_camera.has_value());
  EXPECT_EQ(set.depth_camera->fx, 575.8157);
  EXPECT_EQ(set.depth_camera->baseline, 0.075);
  const CorrespondenceSet again = ParseCorrespondences(FormatCorrespondences(set), "again.yaml");
  ASSERT_TRUE(again.depth_camera.has_value());
  EXPECT_EQ(again.depth_camera->cy, 235.5);
  EXPECT_FALSE(ParseCorrespondences(kValid, "c.yaml").depth_camera.has_value());  // optional
  EXPECT_NE(ErrorOf(Replace(with_camera, "baseline: 0.075", "baseline: -1"))
                .find("depth_camera.baseline"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(with_camera, ", baseline: 0.075", "")).find("baseline"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf(Replace(with_camera, "cx: 314.5", "k1: 0.1, cx: 314.5")).find("depth_camera.k1"),
      std::string::npos);
}

}  // namespace
}  // namespace lkcalib
