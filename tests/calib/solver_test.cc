// The solvers' extra parameters (calib/solver.h): columns named from the declaration,
// standard deviations and correlations from the covariance, errors by name, and the
// observations corrected through the declaring solver's own function.
#include "lkcalib/calib/solver.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lkcalib/calib/registry.h"
#include "lkcalib/calib/solvers/rotation_translation_depth.h"

namespace lkcalib {
namespace {

// A solver of our own making that estimates two things besides the extrinsic.
const ExtraParametersSpec& TwoParameterSpec() {
  static const ExtraParametersSpec spec{
      "lens", "", "a focal and a skew", "the lens",
      {{"focal_px", "focal", "px", 2, ""}, {"skew", "skew", "", 4, ""}},
      {}, "", "", nullptr};
  return spec;
}

TEST(ExtraParameters, ColumnsAreLabelErrSuffixUnit) {
  const ExtraParametersSpec& spec = TwoParameterSpec();
  EXPECT_EQ(spec.ErrorColumn(0), "focal_err_px");
  EXPECT_EQ(spec.ErrorColumn(0, "_rms"), "focal_err_rms_px");
  EXPECT_EQ(spec.ErrorColumn(1), "skew_err");
  EXPECT_EQ(DepthUnitSpec().ErrorColumn(1, "_rms"), "offset_err_rms_px");
}

TEST(ExtraParameters, TheTableDeclaresRtDepthsUnitOnce) {
  const std::vector<ExtraColumn> columns = ExtraParameterColumns();
  ASSERT_EQ(columns.size(), 2u);
  EXPECT_STREQ(columns[0].declared().name, "scale");
  EXPECT_STREQ(columns[1].declared().name, "disparity_offset_px");
  EXPECT_EQ(FindSolver("rt-depth")->extras, &DepthUnitSpec());
  EXPECT_EQ(FindSolver("rt")->extras, nullptr);
}

// A covariance built from known standard deviations and correlations gives them back:
// the focal is correlated 0.6 with tz and 0.3 with rx, the skew -0.8 with ry.
TEST(ExtraParameters, StandardDeviationsAndLargestCorrelationFromTheCovariance) {
  Eigen::VectorXd sd(8);
  sd << 0.01, 0.02, 0.03, 0.004, 0.005, 0.006, 1.5, 0.002;
  Eigen::MatrixXd correlation = Eigen::MatrixXd::Identity(8, 8);
  correlation(6, 5) = correlation(5, 6) = 0.6;
  correlation(6, 0) = correlation(0, 6) = 0.3;
  correlation(7, 1) = correlation(1, 7) = -0.8;
  ExtraParameters extras;
  extras.spec = &TwoParameterSpec();
  extras.estimates.resize(2);
  extras.covariance = sd.asDiagonal() * correlation * sd.asDiagonal();
  extras.FillFromCovariance();
  EXPECT_NEAR(extras.estimates[0].std_dev, 1.5, 1e-12);
  EXPECT_NEAR(extras.estimates[1].std_dev, 0.002, 1e-12);
  EXPECT_NEAR(extras.estimates[0].max_correlation, 0.6, 1e-12);
  EXPECT_EQ(extras.estimates[0].correlated_with, "tz");
  EXPECT_NEAR(extras.estimates[1].max_correlation, 0.8, 1e-12);
  EXPECT_EQ(extras.estimates[1].correlated_with, "ry");
}

TEST(ExtraParameters, ErrorsAreFoundMinusTrueForTheNamedOnes) {
  ExtraParameters extras;
  extras.spec = &TwoParameterSpec();
  extras.estimates.resize(2);
  extras.estimates[0].value = 580.25;
  extras.estimates[1].value = 0.001;
  const ExtraTruth errors = ExtraErrors(extras, {{"skew", 0.0015}, {"unknown", 3.0}});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].first, "skew");
  EXPECT_NEAR(errors[0].second, -0.0005, 1e-15);
  EXPECT_TRUE(ExtraErrors(extras, {}).empty());
}

// rt-depth's correction of the planes goes through its declaration, and is the
// geometry's CorrectPlane; a result without extras leaves the planes as measured.
TEST(ExtraParameters, ObservationsAreCorrectedThroughTheDeclaringSolver) {
  PoseObservation pose;
  pose.plane_in_camera.normal = Eigen::Vector3d(0.1, -0.2, -1.0).normalized();
  pose.plane_in_camera.distance = 2.0;
  SolverResult rt;
  EXPECT_EQ(CorrectedObservations({pose}, rt)[0].plane_in_camera.distance, 2.0);
  SolverResult depth;
  depth.extras.emplace();
  depth.extras->spec = &DepthUnitSpec();
  depth.extras->estimates.resize(2);
  depth.extras->estimates[0].value = 1.02;
  depth.extras->estimates[1].value = 0.3;
  depth.extras->constants = {43.2};
  const Plane expected = CorrectPlane(pose.plane_in_camera, DepthCorrection{1.02, 0.3}, 43.2);
  const Plane corrected = CorrectedObservations({pose}, depth)[0].plane_in_camera;
  EXPECT_DOUBLE_EQ(corrected.distance, expected.distance);
  EXPECT_TRUE(corrected.normal.isApprox(expected.normal, 1e-15));
  EXPECT_NE(corrected.distance, 2.0);
}

}  // namespace
}  // namespace lkcalib
