// `lkcalib rig` without a laser (pipeline/calibrate_planes_rig.h) end to end on rendered
// captures: the paper's rig with its colour camera seeing the chessboard, a Kinect whose own
// focal length is 584 px (nominal 575.8) and whose disparity is 0.4 px off, as no file of the
// repository has it; extract --planes-only for each camera, then the rig. The unit and
// camera_from_depth it finds are within their stated sigmas of the truth over four captures
// (chi2 on 4 x 8 degrees of freedom), the corrected unit is written, a given link bent by 1 deg
// is named, and bad input is one line, exit 2, nothing written.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Cholesky>
#include <fstream>
#include <string>

#include "cli/cli_test_fixture.h"
#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/io/dataset.h"
#include "lkcalib/io/depth_unit_file.h"
#include "lkcalib/io/geometry_yaml.h"

namespace lkcalib {
namespace {

constexpr double kUnitFx = 584.0, kOffsetPx = 0.4, kNominalFx = 575.8157, kBaseline = 0.075;

class RigPlanesCommand : public CliTest {
 protected:
  // Each ctest test is a process of its own: a capture is simulated when a test first needs
  // it (the first test four, the others one).
  static void SetUpTestSuite() { folder_s_ = testing::FreshFolder("lkcalib_rig_planes_command"); }
  static bool Simulated(int k) {
    const std::string cap = Capture(k);
    if (std::filesystem::exists(cap + "/color.yaml")) return true;
    const std::string binary = LKCALIB_BINARY;
    const std::string quiet = " >> " + (folder_s_ / "log.txt").string() + " 2>&1";
    const std::string sim = (folder_s_ / ("sim" + std::to_string(k) + ".yaml")).string();
    std::ofstream(sim) << "format: lkcalib-sim/1\nbase: " << LKCALIB_SOURCE_DIR
                       << "/experiments/sim/paper_color_chessboard.yaml\nseed: " << 31 + k
                       << "\ndepth_camera:\n  unit_fx: " << kUnitFx << "\n  unit_fy: " << kUnitFx
                       << "\n  unit_disparity_offset_px: " << kOffsetPx << "\n";
    const bool ok =
        std::system((binary + " simulate --config " + sim + " --out " + cap + quiet).c_str()) ==
            0 &&
        std::system((binary + " extract --planes-only --dataset " + cap + " --out " + cap +
                     "/depth.yaml" + quiet)
                        .c_str()) == 0 &&
        std::system((binary + " extract --planes-only --dataset " + cap + " --camera color --out " +
                     cap + "/color.yaml" + quiet)
                        .c_str()) == 0;
    if (!ok || k != 0) return ok;
    std::ofstream((folder_s_ / "truth.yaml").string())
        << "camera_from_depth: " << FormatTransform(*ReadDataset(cap).camera_from_depth) << "\n";
    // The nominal unit the captures' depth was converted with.
    WriteDepthUnit((folder_s_ / "nominal_unit.yaml").string(),
                   DepthUnitOf(ReadDataset(cap).Find(StreamKind::kDepth)->depth));
    return true;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(folder_s_); }
  static std::string Capture(int k) { return (folder_s_ / ("cap" + std::to_string(k))).string(); }
  static std::string Shared(const std::string& name) { return (folder_s_ / name).string(); }
  static std::string Inputs(int k) {
    return "rig --depth " + Capture(k) + "/depth.yaml --color " + Capture(k) + "/color.yaml";
  }

  static constexpr int kCaptures = 4;
  static inline std::filesystem::path folder_s_;
};

TEST_F(RigPlanesCommand, TheUnitAndTheLinkAreWithinTheirSigmasOfTheTruth) {
  for (int k = 0; k < kCaptures; ++k) ASSERT_TRUE(Simulated(k)) << Slurp(Shared("log.txt"));
  const RigidTransform truth = *ReadDataset(Capture(0)).camera_from_depth;
  // The true correction of the nominal unit (geometry/depth_correction.h): s = f_unit / f,
  // beta = -delta / (b f s).
  const double s = kUnitFx / kNominalFx;
  const double beta = -kOffsetPx / (kBaseline * kNominalFx) / s;
  double chi2 = 0.0;
  for (int k = 0; k < kCaptures; ++k) {
    const CommandRun run = Lkcalib(Inputs(k) + " --unit rt-depth --out " + Path("rig.yaml"));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    std::cout << run.out;
    const YAML::Node rig = YAML::LoadFile(Path("rig.yaml"));
    EXPECT_TRUE(rig["weighting"]["per_pose_covariance"].as<bool>());
    const RigidTransform found = ReadNamedTransform(Path("rig.yaml"), "camera_from_depth");
    const YAML::Node c = rig["depth_unit_correction"];
    Eigen::Matrix<double, 8, 1> error;
    error << LogRotation(found.rotation * truth.rotation.transpose()),
        found.translation - truth.translation, c["focal_scale"].as<double>() - s,
        c["inverse_depth_offset_per_m"].as<double>() - beta;
    Eigen::Matrix<double, 8, 8> covariance;
    const int rows[8] = {0, 1, 2, 3, 4, 5, 6, 8};
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j)
        covariance(i, j) = rig["covariance"][9 * rows[i] + rows[j]].as<double>();
    const double one = error.dot(covariance.ldlt().solve(error));
    std::cout << "capture " << k << ": chi2 of the error " << one << " on 8\n";
    chi2 += one;
  }
  // chi2 on 32 degrees of freedom: between its 0.1 % and 99.9 % points.
  EXPECT_GT(chi2, 12.8);
  EXPECT_LT(chi2, 62.5);
}

TEST_F(RigPlanesCommand, WritesTheCorrectedUnitAndTestsAGivenLink) {
  ASSERT_TRUE(Simulated(0)) << Slurp(Shared("log.txt"));
  const CommandRun run =
      Lkcalib(Inputs(0) + " --unit free --depth-unit " + Shared("nominal_unit.yaml") +
              " --depth-unit-out " + Path("unit.yaml") + " --camera-from-depth " +
              Shared("truth.yaml") + " --out " + Path("rig.yaml"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("given camera_from_depth (" + Shared("truth.yaml") + ") - ours: "),
            std::string::npos)
      << run.out;
  const DepthUnit unit = ReadDepthUnit(Path("unit.yaml"));
  // Its depth at 1 and 3 m against the simulated unit's: 1/z = s / z_true + delta / (b f).
  const DepthUnit nominal = ReadDepthUnit(Shared("nominal_unit.yaml"));
  for (const double z : {1.0, 3.0}) {
    const double raw =
        nominal.RawOf(1.0 / (kUnitFx / kNominalFx / z + kOffsetPx / (kBaseline * kNominalFx)));
    EXPECT_NEAR(1.0 / (unit.c1 * raw + unit.c0), z, 0.01 * z) << z;
  }
  EXPECT_NEAR(unit.camera.fx, kUnitFx, 0.01 * kUnitFx);
  const YAML::Node rig = YAML::LoadFile(Path("rig.yaml"));
  EXPECT_EQ(rig["unit_model"].as<std::string>(), "free");
  EXPECT_LT(rig["given"][0]["against_its_data"]["rotation_deg"].as<double>(), 0.3);
  EXPECT_LT(rig["given"][0]["against_its_data"]["translation_mm"].as<double>(), 10.0);
  // The truth bent by 1 deg about y is named.
  RigidTransform bent = *ReadDataset(Capture(0)).camera_from_depth;
  bent.rotation = ExpRotation(Eigen::Vector3d(0, M_PI / 180, 0)) * bent.rotation;
  std::ofstream(Path("bent.yaml")) << "camera_from_depth: " << FormatTransform(bent) << "\n";
  const CommandRun bent_run = Lkcalib(Inputs(0) + " --camera-from-depth " + Path("bent.yaml"));
  ASSERT_EQ(bent_run.exit_code, 0) << bent_run.err;
  EXPECT_NE(bent_run.out.find("differs from what the planes say"), std::string::npos)
      << bent_run.out;
}

TEST_F(RigPlanesCommand, BadInputIsOneLineAndExitTwo) {
  ASSERT_TRUE(Simulated(0)) << Slurp(Shared("log.txt"));
  // Planes only against a file with a laser.
  CommandRun run = Lkcalib("extract --dataset " + Capture(0) + " --out " + Path("laser.yaml"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  run = Lkcalib("rig --depth " + Path("laser.yaml") + " --color " + Capture(0) +
                "/color.yaml --out " + Path("rig.yaml"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(Capture(0) + "/color.yaml: laser_points: expected"), std::string::npos)
      << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  // A corrected unit asked for without the unit to correct.
  run = Lkcalib(Inputs(0) + " --depth-unit-out " + Path("unit.yaml"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--depth-unit-out: expected --depth-unit"), std::string::npos) << run.err;
  // A unit other than the planes were made with.
  DepthUnit other = ReadDepthUnit(Shared("nominal_unit.yaml"));
  other.camera.fx = 590.0;
  WriteDepthUnit(Path("other.yaml"), other);
  run = Lkcalib(Inputs(0) + " --depth-unit " + Path("other.yaml") + " --depth-unit-out " +
                Path("unit.yaml") + " --out " + Path("rig.yaml"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("depth_camera.fx: expected the unit's 590.0000"), std::string::npos)
      << run.err;
  // An unknown model.
  run = Lkcalib(Inputs(0) + " --unit linear");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--unit: expected none, rt-depth or free"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(Path("rig.yaml")));
  EXPECT_FALSE(std::filesystem::exists(Path("unit.yaml")));
}

}  // namespace
}  // namespace lkcalib
