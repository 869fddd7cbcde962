// A camera-laser calibration: planes in a colour camera's frame (frame_plane: camera, no
// camera_from_depth, no depth camera) calibrate with every solver that does not model a
// depth camera and write camera_from_laser. The property checked beside the file's keys:
// Eq. (3) holds in any camera frame, so the same poses moved into a camera at a known
// camera_from_depth must give camera_from_depth * depth_from_laser for every method.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>
#include <string>

#include "cli/cli_test_fixture.h"
#include "lkcalib/common/error.h"
#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/io/calibration.h"
#include "lkcalib/io/correspondences.h"
#include "lkcalib/io/geometry_yaml.h"

namespace lkcalib {
namespace {

using CalibrateCameraFrame = CliTest;

const char kExample[] = LKCALIB_SOURCE_DIR "/datasets/examples/paper_rig_16poses.yaml";
const char kExampleTruth[] =
    LKCALIB_SOURCE_DIR "/datasets/examples/paper_rig_16poses.ground_truth.yaml";

// A colour camera 4.5 cm beside the depth camera, turned 3 deg about its vertical axis and
// 1 deg about its horizontal axis.
RigidTransform CameraFromDepth() {
  RigidTransform camera_from_depth;
  camera_from_depth.rotation = (Eigen::AngleAxisd(3.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(1.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
  camera_from_depth.translation = Eigen::Vector3d(-0.045, 0.002, 0.001);
  return camera_from_depth;
}

RigidTransform Compose(const RigidTransform& a_from_b, const RigidTransform& b_from_c) {
  RigidTransform a_from_c;
  a_from_c.rotation = a_from_b.rotation * b_from_c.rotation;
  a_from_c.translation = a_from_b.rotation * b_from_c.translation + a_from_b.translation;
  return a_from_c;
}

// The example's planes moved into the camera: n_c = R n_d, d_c = d_d + n_c . t.
std::string CameraFrameFile(const RigidTransform& camera_from_depth) {
  CorrespondenceSet set = ReadCorrespondences(kExample);
  for (PoseObservation& pose : set.poses) {
    const Eigen::Vector3d normal = camera_from_depth.rotation * pose.plane_in_camera.normal;
    pose.plane_in_camera =
        Plane{normal, pose.plane_in_camera.distance + normal.dot(camera_from_depth.translation)}
            .Canonical();
  }
  set.frame_plane = "camera";  // and no camera_from_depth: the planes stay in the camera
  return FormatCorrespondences(set);
}

TEST_F(CalibrateCameraFrame, EverySolverWritesCameraFromLaserEqualToTheDepthOnesMoved) {
  const RigidTransform camera_from_depth = CameraFromDepth();
  std::ofstream(Path("camera.yaml")) << CameraFrameFile(camera_from_depth);
  const RigidTransform camera_from_laser =
      Compose(camera_from_depth, ReadDepthFromLaser(kExampleTruth));
  std::ofstream(Path("truth.yaml"))
      << "camera_from_laser: " << FormatTransform(camera_from_laser) << "\n";

  const CommandRun camera =
      Lkcalib("calibrate --correspondences " + Path("camera.yaml") + " --ground-truth " +
              Path("truth.yaml") + " --output " + Path("camera_calib.yaml"));
  ASSERT_EQ(camera.exit_code, 0) << camera.err;
  EXPECT_NE(camera.out.find("camera_from_laser"), std::string::npos) << camera.out;
  EXPECT_NE(camera.out.find("vs truth"), std::string::npos) << camera.out;
  const CommandRun depth = Lkcalib("calibrate --correspondences " + std::string(kExample) +
                                   " --output " + Path("depth_calib.yaml"));
  ASSERT_EQ(depth.exit_code, 0) << depth.err;

  const std::string yaml = Slurp(Path("camera_calib.yaml"));
  EXPECT_NE(yaml.find("convention: p_camera = R * p_laser + t   # camera_from_laser\n"),
            std::string::npos)
      << yaml.substr(0, 300);
  EXPECT_NE(yaml.find("\nparent_frame: camera "), std::string::npos);
  EXPECT_EQ(yaml.find("rt-depth"), std::string::npos);
  EXPECT_EQ(yaml.find("nan"), std::string::npos);

  const CalibrationFile in_camera = ReadCalibration(Path("camera_calib.yaml"));
  const CalibrationFile in_depth = ReadCalibration(Path("depth_calib.yaml"));
  EXPECT_EQ(in_camera.parent_frame, "camera");
  EXPECT_EQ(in_depth.parent_frame, "depth");
  ASSERT_EQ(in_camera.methods.size(), in_depth.methods.size());
  ASSERT_GE(in_camera.methods.size(), 4u);  // linear, t, rt, beam (and rt-ipopt when built)
  for (size_t m = 0; m < in_camera.methods.size(); ++m) {
    const CalibratedMethod& c = in_camera.methods[m];
    EXPECT_EQ(c.name, in_depth.methods[m].name);
    const RigidTransform expected =
        Compose(camera_from_depth, in_depth.methods[m].depth_from_laser);
    // The solvers' tolerances, not the file's digits, limit the agreement.
    EXPECT_LT((c.depth_from_laser.rotation - expected.rotation).norm(), 1e-5) << c.name;
    EXPECT_LT((c.depth_from_laser.translation - expected.translation).norm(), 1e-5) << c.name;
    // And the estimate is near the truth, not merely consistent.
    EXPECT_LT((c.depth_from_laser.translation - camera_from_laser.translation).norm(), 0.05)
        << c.name;
  }

  // What needs a depth camera refuses, naming why; what was there is kept.
  std::ofstream(Path("old.yaml")) << "old\n";
  const CommandRun named = Lkcalib("calibrate --correspondences " + Path("camera.yaml") +
                                   " --methods rt,rt-depth --output " + Path("old.yaml"));
  EXPECT_EQ(named.exit_code, 2);
  EXPECT_NE(named.err.find("--methods: rt-depth cannot calibrate"), std::string::npos) << named.err;
  EXPECT_EQ(Slurp(Path("old.yaml")), "old\n");
  // Fusing needs depth_from_laser: the file says what it is instead.
  try {
    in_camera.RequireDepthFrame("fusing");
    ADD_FAILURE() << "a camera_from_laser calibration was taken for fusing";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("camera_calib.yaml: parent_frame: expected depth"),
              std::string::npos)
        << error.what();
  }
  EXPECT_NO_THROW(in_depth.RequireDepthFrame("fusing"));

  // Exported from the colour camera's optical frame.
  const CommandRun exported =
      Lkcalib("export --calibration " + Path("camera_calib.yaml") + " --format yaml");
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_NE(exported.out.find("parent_frame: camera_color_optical_frame"), std::string::npos)
      << exported.out;
}

}  // namespace
}  // namespace lkcalib
