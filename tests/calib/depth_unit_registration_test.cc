// camera_from_depth and the depth unit from the planes both cameras saw
// (calib/depth_unit_registration.h), on synthetic boards: the unit's correction is the exact
// inverse of rt-depth's forward model (geometry/depth_correction.h, MeasuredPlane); exact
// planes give the truth back; planes drawn with their stated covariances give errors whose
// chi2 against the stated covariance is what its degrees of freedom say; a pose seen wrong is
// left out; boards that leave the unit free are refused.
#include "lkcalib/calib/depth_unit_registration.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <random>

#include "calib/plane_map.h"
#include "lkcalib/common/error.h"
#include "lkcalib/geometry/depth_correction.h"
#include "lkcalib/sensor/depth_unit.h"

namespace lkcalib {
namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr double kBaselineFocal = 0.075 * 575.8157;

RigidTransform TrueCameraFromDepth() {
  RigidTransform t;
  t.rotation = Eigen::AngleAxisd(0.7 * kDegree, Eigen::Vector3d(0.3, -0.9, 0.2).normalized())
                   .toRotationMatrix();
  t.translation = Eigen::Vector3d(-0.025, 0.004, 0.002);
  return t;
}

using testing::MapPlane;

// The isotropic covariance of a plane: normal_sigma about each tangent axis, distance_sigma.
Eigen::Matrix4d PlaneCovariance(const Plane& plane, double normal_sigma, double distance_sigma) {
  const Eigen::Vector3d& n = plane.normal;
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
  covariance.topLeftCorner<3, 3>() =
      normal_sigma * normal_sigma * (Eigen::Matrix3d::Identity() - n * n.transpose());
  covariance(3, 3) = distance_sigma * distance_sigma;
  return covariance;
}

Plane Perturbed(const Plane& plane, double normal_sigma, double distance_sigma,
                std::mt19937_64* generator) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  Eigen::Vector3d w(gauss(*generator), gauss(*generator), gauss(*generator));
  w -= w.dot(plane.normal) * plane.normal;  // a tilt, not a turn about the normal
  return Plane{ExpRotation(normal_sigma * w) * plane.normal,
               plane.distance + distance_sigma * gauss(*generator)};
}

// Boards at 0.8-3 m, tilted up to 35 deg in both axes, seen by a unit with rt-depth's error
// `unit` and by a colour camera; sigmas grow with distance as a Kinect's and a PnP's do.
std::vector<UnitPlanePair> MakePairs(std::uint64_t seed, const DepthCorrection& unit, int poses,
                                     bool noisy) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> distance(0.8, 3.0), tilt(-35.0, 35.0);
  std::vector<UnitPlanePair> pairs;
  for (int k = 0; k < poses; ++k) {
    const double d = distance(generator);
    const Eigen::Vector3d normal =
        (Eigen::AngleAxisd(tilt(generator) * kDegree, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(tilt(generator) * kDegree, Eigen::Vector3d::UnitY()) *
         Eigen::Vector3d::UnitZ());
    const Plane truth{normal, d};  // in the depth frame
    UnitPlanePair pair;
    pair.id = k;
    const Plane measured = MeasuredPlane(truth, unit, kBaselineFocal);
    const double depth_normal = 0.05 * kDegree * d * d, depth_distance = 0.0005 * d * d;
    const double color_normal = 0.1 * kDegree * d, color_distance = 0.001 * d;
    const Plane color = MapPlane(TrueCameraFromDepth(), truth);
    pair.depth = noisy ? Perturbed(measured, depth_normal, depth_distance, &generator) : measured;
    pair.color = noisy ? Perturbed(color, color_normal, color_distance, &generator) : color;
    pair.depth_covariance = PlaneCovariance(measured, depth_normal, depth_distance);
    pair.color_covariance = PlaneCovariance(color, color_normal, color_distance);
    pairs.push_back(pair);
  }
  return pairs;
}

DepthCorrection TrueUnit() { return DepthCorrection{1.012, 0.6}; }

TEST(UnitCorrection, InvertsRtDepthsForwardModel) {
  const DepthCorrection unit = TrueUnit();
  UnitCorrection correction;
  correction.focal_scale = unit.scale;
  correction.disparity_scale = 1.0 / unit.scale;
  correction.inverse_depth_offset = -unit.disparity_offset_px / kBaselineFocal / unit.scale;
  const Plane truth{Eigen::Vector3d(0.3, -0.2, 0.9).normalized(), 1.7};
  const Plane back = correction.Apply(MeasuredPlane(truth, unit, kBaselineFocal));
  EXPECT_NEAR((back.normal - truth.normal).norm(), 0.0, 1e-12);
  EXPECT_NEAR(back.distance, truth.distance, 1e-12);
  EXPECT_NEAR(correction.DisparityOffsetPx(kBaselineFocal), unit.disparity_offset_px, 1e-12);
  // The same as rt-depth's own correction of the plane and of the unit.
  const Plane rt = CorrectPlane(MeasuredPlane(truth, unit, kBaselineFocal), unit, kBaselineFocal);
  EXPECT_NEAR((back.normal - rt.normal).norm(), 0.0, 1e-12);
  DepthIntrinsics nominal;
  nominal.raw_offset = 1090;
  const DepthUnit a = RescaledUnit(DepthUnitOf(nominal), correction.focal_scale,
                                   correction.disparity_scale, correction.inverse_depth_offset);
  const DepthUnit b = CorrectedUnit(DepthUnitOf(nominal), unit.scale, unit.disparity_offset_px,
                                    nominal.baseline * nominal.fx);
  EXPECT_NEAR(a.c0, b.c0, 1e-12);
  EXPECT_NEAR(a.c1, b.c1, 1e-15);
  EXPECT_NEAR(a.camera.fx, b.camera.fx, 1e-9);
}

TEST(DepthUnitRegistration, ExactPlanesGiveTheTruth) {
  for (const UnitModel model : {UnitModel::kRtDepth, UnitModel::kFree}) {
    UnitRegistrationOptions options;
    options.model = model;
    const UnitRegistration r = RegisterDepthUnit(MakePairs(1, TrueUnit(), 12, false), options, "t");
    EXPECT_TRUE(r.weighted);
    EXPECT_TRUE(r.rejected.empty());
    EXPECT_LT(RotationAngleBetween(r.camera_from_depth.rotation, TrueCameraFromDepth().rotation),
              1e-8);
    EXPECT_LT((r.camera_from_depth.translation - TrueCameraFromDepth().translation).norm(), 1e-8);
    EXPECT_NEAR(r.correction.focal_scale, TrueUnit().scale, 1e-8);
    EXPECT_NEAR(r.correction.disparity_scale, 1.0 / TrueUnit().scale, 1e-8);
    EXPECT_NEAR(r.correction.DisparityOffsetPx(kBaselineFocal), TrueUnit().disparity_offset_px,
                1e-6);
  }
}

// The stated covariance holds: over 300 captures the mean chi2 of the error against it is
// its degrees of freedom (8 for rt-depth's model: 6 of the link, s and beta), and no more
// than 3 % fall beyond the 1 % level. The pose test's false alarms: a capture without a bad
// pose has one left out in at most 3 % of the captures (its level is 1 %).
TEST(DepthUnitRegistration, TheCovarianceHoldsOverManyCaptures) {
  const int trials = 300;
  double sum = 0.0;
  int beyond = 0, false_alarms = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const std::vector<UnitPlanePair> pairs = MakePairs(100 + trial, TrueUnit(), 14, true);
    false_alarms +=
        RegisterDepthUnit(pairs, UnitRegistrationOptions(), "t").rejected.empty() ? 0 : 1;
    UnitRegistrationOptions options;
    options.pose_significance = 0.0;  // no pose left out: the draws are Gaussian
    const UnitRegistration r = RegisterDepthUnit(pairs, options, "t");
    Eigen::Matrix<double, 8, 1> error;
    error << LogRotation(r.camera_from_depth.rotation * TrueCameraFromDepth().rotation.transpose()),
        r.camera_from_depth.translation - TrueCameraFromDepth().translation,
        r.correction.focal_scale - TrueUnit().scale,
        r.correction.inverse_depth_offset +
            TrueUnit().disparity_offset_px / kBaselineFocal / TrueUnit().scale;
    Eigen::Matrix<double, 8, 8> covariance;
    const int rows[8] = {0, 1, 2, 3, 4, 5, 6, 8};
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) covariance(i, j) = r.covariance(rows[i], rows[j]);
    const double chi2 = error.dot(covariance.ldlt().solve(error));
    sum += chi2;
    beyond += chi2 > 20.09 ? 1 : 0;  // chi2(8) at p = 0.01
  }
  std::cout << "mean chi2 " << sum / trials << " (8 expected), " << beyond << " of " << trials
            << " beyond the 1 % level; " << false_alarms << " with a pose left out\n";
  EXPECT_GT(sum / trials, 8.0 / 1.3);
  EXPECT_LT(sum / trials, 8.0 * 1.3);
  EXPECT_LE(beyond, trials * 3 / 100);
  EXPECT_LE(false_alarms, trials * 3 / 100);
}

TEST(DepthUnitRegistration, APoseSeenWrongIsLeftOut) {
  std::vector<UnitPlanePair> pairs = MakePairs(7, TrueUnit(), 14, true);
  pairs[5].depth.distance += 0.08;  // the depth camera saw another surface
  const UnitRegistration r = RegisterDepthUnit(pairs, UnitRegistrationOptions(), "t");
  ASSERT_EQ(r.rejected.size(), 1u);
  EXPECT_EQ(r.rejected[0].id, 5);
  EXPECT_NEAR(r.correction.focal_scale, TrueUnit().scale, 0.01);
}

TEST(DepthUnitRegistration, BoardsThatLeaveTheUnitFreeAreRefused) {
  // Every board at one distance: the disparity scale and offset act the same on all.
  std::vector<UnitPlanePair> pairs;
  std::mt19937_64 generator(3);
  std::uniform_real_distribution<double> small(-0.5, 0.5);
  for (int k = 0; k < 10; ++k) {
    const Plane truth{(Eigen::AngleAxisd(small(generator) * kDegree, Eigen::Vector3d::UnitX()) *
                       Eigen::AngleAxisd(10.0 * (k % 3 - 1) * kDegree, Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(10.0 * (k % 2) * kDegree, Eigen::Vector3d::UnitX()) *
                       Eigen::Vector3d::UnitZ()),
                      1.5};
    const Plane measured = MeasuredPlane(truth, TrueUnit(), kBaselineFocal);
    const Plane color = MapPlane(TrueCameraFromDepth(), truth);
    pairs.push_back({k, Perturbed(measured, 0.1 * kDegree, 0.002, &generator),
                     PlaneCovariance(measured, 0.1 * kDegree, 0.002),
                     Perturbed(color, 0.1 * kDegree, 0.002, &generator),
                     PlaneCovariance(color, 0.1 * kDegree, 0.002)});
  }
  UnitRegistrationOptions options;
  options.model = UnitModel::kFree;
  try {
    RegisterDepthUnit(pairs, options, "caps.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("caps.yaml: the planes do not determine"),
              std::string::npos)
        << error.what();
  }
  // camera_from_depth alone they do determine.
  options.model = UnitModel::kNone;
  EXPECT_NO_THROW(RegisterDepthUnit(pairs, options, "caps.yaml"));
}

TEST(DepthUnitRegistration, WithoutCovariancesEveryPoseWeighsTheSame) {
  std::vector<UnitPlanePair> pairs = MakePairs(9, TrueUnit(), 14, true);
  pairs[0].depth_covariance.reset();
  const UnitRegistration r = RegisterDepthUnit(pairs, UnitRegistrationOptions(), "t");
  EXPECT_FALSE(r.weighted);
  EXPECT_GT(r.normal_sigma, 0.0);
  EXPECT_GT(r.distance_sigma, 0.0);
  EXPECT_NEAR(r.correction.focal_scale, TrueUnit().scale, 0.02);
}

}  // namespace
}  // namespace lkcalib
