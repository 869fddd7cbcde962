// `lkcalib rig` end to end on a rendered capture: a colour camera placed at a pose that is in
// no file of the repository, 16 poses of the paper's chessboard seen by the depth camera,
// the colour camera and a laser without print bias; extract for each camera, then the rig.
// The joint links land near the truth and the loop closes; the true links given pass their
// test, a camera_from_depth bent by 1 deg is named; bad input is one line and exit 2.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <fstream>
#include <string>

#include "cli/cli_test_fixture.h"
#include "lkcalib/geometry/transform_error.h"
#include "lkcalib/io/dataset.h"
#include "lkcalib/io/geometry_yaml.h"

namespace lkcalib {
namespace {

RigidTransform Parse(const YAML::Node& node) {
  RigidTransform t;
  for (int k = 0; k < 9; ++k) t.rotation(k / 3, k % 3) = node["R"][k].as<double>();
  for (int k = 0; k < 3; ++k) t.translation(k) = node["t"][k].as<double>();
  return t;
}

class RigCommand : public CliTest {
 protected:
  // Simulated once for the suite's tests.
  static void SetUpTestSuite() {
    folder_s_ = testing::FreshFolder("lkcalib_rig_command");
    const std::string cap = (folder_s_ / "cap").string();
    RigidTransform camera_from_depth;
    camera_from_depth.rotation =
        Eigen::AngleAxisd(0.0286, Eigen::Vector3d(0.011, 0.025, 0.009).normalized())
            .toRotationMatrix();
    camera_from_depth.translation = Eigen::Vector3d(0.041, -0.012, 0.006);
    std::ofstream((folder_s_ / "sim.yaml").string())
        << "format: lkcalib-sim/1\nbase: " << LKCALIB_SOURCE_DIR
        << "/experiments/sim/paper_color_chessboard.yaml\nlaser:\n  bias_black: 0.0\n"
        << "color_camera:\n  camera_from_depth: " << FormatTransform(camera_from_depth) << "\n";
    const std::string binary = LKCALIB_BINARY;
    const std::string quiet = " > " + (folder_s_ / "log.txt").string() + " 2>&1";
    ok_ =
        std::system((binary + " simulate --config " + (folder_s_ / "sim.yaml").string() +
                     " --out " + cap + quiet)
                        .c_str()) == 0 &&
        std::system((binary + " extract --dataset " + cap + " --out " + cap + "/depth.yaml" + quiet)
                        .c_str()) == 0 &&
        std::system((binary + " extract --dataset " + cap + " --camera color --out " + cap +
                     "/color.yaml" + quiet)
                        .c_str()) == 0;
    const Dataset dataset = ReadDataset(cap);
    std::ofstream((folder_s_ / "truth.yaml").string())
        << "depth_from_laser: " << FormatTransform(*dataset.depth_from_laser)
        << "\ncamera_from_depth: " << FormatTransform(*dataset.camera_from_depth)
        << "\ncamera_from_laser: " << FormatTransform(*dataset.CameraFromLaser()) << "\n";
    RigidTransform bent = *dataset.camera_from_depth;
    bent.rotation = Eigen::AngleAxisd(M_PI / 180.0, Eigen::Vector3d::UnitY()) * bent.rotation;
    std::ofstream((folder_s_ / "factory.yaml").string())
        << "camera_from_depth: " << FormatTransform(bent) << "\n";
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(folder_s_); }
  static std::string Shared(const std::string& name) { return (folder_s_ / name).string(); }
  static std::string Inputs() {
    return "rig --depth " + Shared("cap/depth.yaml") + " --color " + Shared("cap/color.yaml");
  }

  static inline std::filesystem::path folder_s_;
  static inline bool ok_ = false;
};

TEST_F(RigCommand, TheJointLinksAreNearTheTruthAndTheLoopCloses) {
  ASSERT_TRUE(ok_) << Slurp(Shared("log.txt"));
  const std::string truth = Shared("truth.yaml");
  const CommandRun run = Lkcalib(Inputs() + " --camera-from-depth " + truth +
                                 " --depth-from-laser " + truth + " --out " + Path("rig.yaml"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::cout << run.out;
  EXPECT_NE(run.out.find("the loop closes"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("is off"), std::string::npos) << run.out;
  const YAML::Node rig = YAML::LoadFile(Path("rig.yaml"));
  EXPECT_EQ(rig["format"].as<std::string>(), "lkcalib-rig/1");
  EXPECT_TRUE(rig["loop"]["closes"].as<bool>());
  const YAML::Node expected = YAML::LoadFile(truth);
  const TransformError cd =
      ErrorBetween(Parse(rig["camera_from_depth"]), Parse(expected["camera_from_depth"]));
  const TransformError cl =
      ErrorBetween(Parse(rig["camera_from_laser"]), Parse(expected["camera_from_laser"]));
  const TransformError dl =
      ErrorBetween(Parse(rig["depth_from_laser"]), Parse(expected["depth_from_laser"]));
  EXPECT_LT(cd.rotation_deg(), 0.3);
  EXPECT_LT(cd.translation_mm(), 10.0);
  EXPECT_LT(cl.rotation_deg(), 0.3);
  EXPECT_LT(cl.translation_mm(), 5.0);
  EXPECT_LT(dl.rotation_deg(), 0.3);
  EXPECT_LT(dl.translation_mm(), 5.0);
  // The poses left out are those whose depth plane (or board pose) is off: each of them
  // more than 0.3 deg or 5 mm from the true plane in one camera.
  const Dataset dataset = ReadDataset(Shared("cap"));
  const YAML::Node depth = YAML::LoadFile(Shared("cap/depth.yaml"));
  for (const YAML::Node& rejected : rig["rejected"]) {
    const int id = rejected["id"].as<int>();
    for (const YAML::Node& pose : depth["poses"]) {
      if (pose["id"].as<int>() != id) continue;
      const Plane& truth = dataset.poses[id].ground_truth->plane_in_depth;
      Eigen::Vector3d normal;
      for (int k = 0; k < 3; ++k) normal(k) = pose["plane"]["normal"][k].as<double>();
      const double angle = std::acos(std::min(1.0, normal.dot(truth.normal))) * 180 / M_PI;
      const double distance =
          1e3 * std::abs(pose["plane"]["distance"].as<double>() - truth.distance);
      std::cout << "left out pose " << id << ": depth plane " << angle << " deg, " << distance
                << " mm from the truth\n";
      EXPECT_TRUE(angle > 0.3 || distance > 5.0) << id;
    }
  }
  // The rig file's links are named transforms: a later run reads them as given links.
  const CommandRun again = Lkcalib(Inputs() + " --camera-from-laser " + Path("rig.yaml"));
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("the loop closes"), std::string::npos) << again.out;
}

TEST_F(RigCommand, ABentGivenCameraFromDepthIsNamed) {
  ASSERT_TRUE(ok_) << Slurp(Shared("log.txt"));
  const CommandRun run = Lkcalib(Inputs() + " --camera-from-depth " + Shared("factory.yaml") +
                                 " --depth-from-laser " + Shared("truth.yaml"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("camera_from_depth as given (" + Shared("factory.yaml") + ") is off"),
            std::string::npos)
      << run.out;
  EXPECT_EQ(run.out.find("depth_from_laser as given"), std::string::npos) << run.out;
}

TEST_F(RigCommand, BadInputIsOneLineAndExitTwo) {
  ASSERT_TRUE(ok_) << Slurp(Shared("log.txt"));
  // The colour correspondences as the depth camera's.
  CommandRun run = Lkcalib("rig --depth " + Shared("cap/color.yaml") + " --color " +
                           Shared("cap/color.yaml") + " --out " + Path("rig.yaml"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(Shared("cap/color.yaml") + ": frame_plane: expected depth"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(std::filesystem::exists(Path("rig.yaml")));
  // A given link file without the link.
  std::ofstream(Path("empty.yaml")) << "something: 1\n";
  run = Lkcalib(Inputs() + " --camera-from-depth " + Path("empty.yaml"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(Path("empty.yaml")), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("camera_from_depth"), std::string::npos) << run.err;
  // A calibration file for camera_from_depth.
  run = Lkcalib(Inputs() + " --significance 1.5");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("significance"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace lkcalib
