// The calibration writer's handling of a solver's extra parameters (eval/calibration_report.h):
// a made-up solver's parameters are written under its key, by their declared names, with
// their standard deviations, correlations and covariance, without the writer knowing it.
#include "lkcalib/eval/calibration_report.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace lkcalib {
namespace {

const ExtraParametersSpec& LensSpec() {
  static const ExtraParametersSpec spec{
      "lens",
      "a made-up solver's",
      "a focal and a skew",
      "the lens",
      {{"focal_px", "focal", "px", 2, "the focal"}, {"skew", "skew", "", 4, ""}},
      {{"pixel_pitch_m", "pitch", "", 6, "fixed"}},
      "within what is known",
      "",
      nullptr};
  return spec;
}

std::vector<PoseObservation> TwoPoses() {
  std::vector<PoseObservation> poses(2);
  for (int j = 0; j < 2; ++j) {
    poses[j].id = j;
    poses[j].plane_in_camera.normal = Eigen::Vector3d(0.0, 0.0, 1.0);
    poses[j].plane_in_camera.distance = 1.5 + j;
    poses[j].points_in_laser = {{0.1, 0.2}, {0.3, -0.1}};
  }
  return poses;
}

SolverResult WithLens(bool determined) {
  SolverResult result;
  result.method = "lens-solver";
  result.extras.emplace();
  ExtraParameters& extras = *result.extras;
  extras.spec = &LensSpec();
  extras.estimates.resize(2);
  extras.estimates[0].value = 581.5;
  extras.estimates[1].value = 0.0012;
  extras.constants = {3e-6};
  extras.covariance = Eigen::MatrixXd::Identity(8, 8) * 4.0;
  (*extras.covariance)(6, 2) = (*extras.covariance)(2, 6) = 2.0;  // focal with rz: 0.5
  extras.FillFromCovariance();
  extras.determined = determined;
  extras.warning = determined ? "" : "the views do not tilt";
  return result;
}

TEST(CalibrationReport, ASolversExtraParametersAreWrittenByTheirDeclaredNames) {
  const std::vector<PoseObservation> poses = TwoPoses();
  const CalibrationReport report = BuildCalibrationReport(poses, poses, {WithLens(true)});
  const std::string text = FormatCalibrationYaml(report);
  const YAML::Node lens = YAML::Load(text)["methods"]["lens-solver"]["lens"];
  ASSERT_TRUE(lens.IsMap()) << text;
  EXPECT_DOUBLE_EQ(lens["focal_px"].as<double>(), 581.5);
  EXPECT_DOUBLE_EQ(lens["skew"].as<double>(), 0.0012);
  EXPECT_DOUBLE_EQ(lens["pixel_pitch_m"].as<double>(), 3e-6);
  EXPECT_TRUE(lens["determined"].as<bool>());
  EXPECT_DOUBLE_EQ(lens["std_dev"]["focal_px"].as<double>(), 2.0);
  EXPECT_DOUBLE_EQ(lens["max_correlation_with_extrinsic"]["focal_px"]["value"].as<double>(), 0.5);
  EXPECT_EQ(lens["max_correlation_with_extrinsic"]["focal_px"]["parameter"].as<std::string>(),
            "rz");
  EXPECT_EQ(lens["max_correlation_with_extrinsic"]["skew"]["parameter"].as<std::string>(), "none");
  ASSERT_EQ(lens["covariance_order"].size(), 8u);
  EXPECT_EQ(lens["covariance_order"][6].as<std::string>(), "focal_px");
  ASSERT_EQ(lens["covariance"].size(), 64u);
  EXPECT_DOUBLE_EQ(lens["covariance"][6 * 8 + 2].as<double>(), 2.0);
  EXPECT_NE(text.find("lens:   # a made-up solver's\n"), std::string::npos) << text;
  EXPECT_NE(text.find("focal_px: 581.5   # the focal\n"), std::string::npos) << text;
}

TEST(CalibrationReport, TheTextNamesTheExtrasAndWarnsWhenUndetermined) {
  const std::vector<PoseObservation> poses = TwoPoses();
  const std::string text =
      FormatTable(BuildCalibrationReport(poses, poses, {WithLens(false)}));
  EXPECT_NE(text.find("lens: focal 581.50 +- 2.00 px, skew 0.0012 +- 2.0000"), std::string::npos)
      << text;
  EXPECT_NE(text.find("0.50 (focal, rz)"), std::string::npos) << text;
  EXPECT_NE(text.find("WARNING: the views do not tilt"), std::string::npos) << text;
}

}  // namespace
}  // namespace lkcalib
