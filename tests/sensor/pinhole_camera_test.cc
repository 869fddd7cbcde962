// The camera model against OpenCV, the reference implementation of both distortion
// models: cv::projectPoints (Brown-Conrady, "plumb_bob") and cv::fisheye::projectPoints
// (equidistant); its Jacobian against central differences; unprojection as its inverse.
#include "lkcalib/sensor/pinhole_camera.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <random>
#include <vector>

namespace lkcalib {
namespace {

PinholeCamera Camera(std::array<int, 2> size, std::array<double, 4> k, LensDistortion model,
                     std::array<double, 5> coefficients) {
  PinholeCamera camera;
  camera.width = size[0];
  camera.height = size[1];
  camera.fx = k[0];
  camera.fy = k[1];
  camera.cx = k[2];
  camera.cy = k[3];
  camera.distortion = model;
  camera.coefficients = coefficients;
  return camera;
}

// A colour camera of the Kinect v1 class with real-looking coefficients.
PinholeCamera BrownConrady() {
  return Camera({640, 480}, {525.0, 522.5, 319.5, 239.5}, LensDistortion::kBrownConrady,
                {0.2624, -0.9531, -0.0054, 0.0026, 1.1633});
}

// A fisheye of the T265 class (848 x 800, about 163 deg).
PinholeCamera Equidistant() {
  return Camera({848, 800}, {286.2, 286.4, 416.5, 403.8}, LensDistortion::kEquidistant,
                {-0.0104, 0.0478, -0.0455, 0.0088, 0.0});
}

// Points in front of the camera, up to `max_slope` off the axis (x/z, y/z).
std::vector<Eigen::Vector3d> PointsInView(double max_slope, int count) {
  std::mt19937_64 generator(7);
  std::uniform_real_distribution<double> slope(-max_slope, max_slope), depth(0.5, 5.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) {
    const double z = depth(generator);
    points.emplace_back(slope(generator) * z, slope(generator) * z, z);
  }
  return points;
}

cv::Matx33d CameraMatrix(const PinholeCamera& camera) {
  return {camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1};
}

std::vector<cv::Point3d> ToCv(const std::vector<Eigen::Vector3d>& points) {
  std::vector<cv::Point3d> out;
  for (const Eigen::Vector3d& p : points) out.emplace_back(p.x(), p.y(), p.z());
  return out;
}

TEST(PinholeCamera, WithoutDistortionIsTheIntrinsicMatrix) {
  const PinholeCamera camera;
  const Eigen::Vector2d pixel = camera.Project({0.3, -0.2, 2.0});
  EXPECT_DOUBLE_EQ(pixel.x(), 575.8157 * 0.15 + 314.5);
  EXPECT_DOUBLE_EQ(pixel.y(), 575.8157 * -0.1 + 235.5);
  const Eigen::Vector3d ray = *camera.Unproject(pixel);
  EXPECT_NEAR((2.0 * ray - Eigen::Vector3d(0.3, -0.2, 2.0)).norm(), 0.0, 1e-12);
}

TEST(PinholeCamera, BrownConradyProjectsAsOpenCvDoes) {
  const PinholeCamera camera = BrownConrady();
  const std::vector<Eigen::Vector3d> points = PointsInView(0.6, 200);
  std::vector<cv::Point2d> expected;
  const std::vector<double> coefficients(camera.coefficients.begin(), camera.coefficients.end());
  cv::projectPoints(ToCv(points), cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), CameraMatrix(camera),
                    coefficients, expected);
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d pixel = camera.Project(points[i]);
    EXPECT_NEAR(pixel.x(), expected[i].x, 1e-9) << i;
    EXPECT_NEAR(pixel.y(), expected[i].y, 1e-9) << i;
  }
}

TEST(PinholeCamera, EquidistantProjectsAsOpenCvsFisheyeDoes) {
  const PinholeCamera camera = Equidistant();
  const std::vector<Eigen::Vector3d> points = PointsInView(2.5, 200);  // up to 74 deg off axis
  std::vector<cv::Point2d> expected;
  const cv::Vec4d coefficients(camera.coefficients[0], camera.coefficients[1],
                               camera.coefficients[2], camera.coefficients[3]);
  cv::fisheye::projectPoints(ToCv(points), expected, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                             CameraMatrix(camera), coefficients);
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d pixel = camera.Project(points[i]);
    EXPECT_NEAR(pixel.x(), expected[i].x, 1e-9) << i;
    EXPECT_NEAR(pixel.y(), expected[i].y, 1e-9) << i;
  }
}

TEST(PinholeCamera, TheJacobianIsTheDerivativeOfTheProjection) {
  for (const PinholeCamera& camera : {PinholeCamera(), BrownConrady(), Equidistant()}) {
    for (const Eigen::Vector3d& point : PointsInView(0.6, 50)) {
      Eigen::Matrix<double, 2, 3> jacobian;
      camera.Project(point, &jacobian);
      for (int k = 0; k < 3; ++k) {
        const double h = 1e-6;
        const Eigen::Vector3d step = h * Eigen::Vector3d::Unit(k);
        const Eigen::Vector2d numeric =
            (camera.Project(point + step) - camera.Project(point - step)) / (2 * h);
        EXPECT_NEAR((jacobian.col(k) - numeric).norm(), 0.0, 1e-4 * (1 + numeric.norm()))
            << ToString(camera.distortion) << " column " << k;
      }
    }
  }
}

TEST(PinholeCamera, UnprojectionInvertsTheProjectionOverTheImage) {
  for (const PinholeCamera& camera : {BrownConrady(), Equidistant()}) {
    for (const Eigen::Vector3d& point : PointsInView(0.5, 100)) {
      const Eigen::Vector2d pixel = camera.Project(point);
      const std::optional<Eigen::Vector3d> ray = camera.Unproject(pixel);
      ASSERT_TRUE(ray.has_value()) << ToString(camera.distortion);
      EXPECT_NEAR((point.z() * *ray - point).norm(), 0.0, 1e-9) << ToString(camera.distortion);
    }
  }
}

TEST(PinholeCamera, ModelNamesAreCameraInfosAndBadIntrinsicsAreRefused) {
  for (const LensDistortion model :
       {LensDistortion::kNone, LensDistortion::kBrownConrady, LensDistortion::kEquidistant}) {
    EXPECT_EQ(ParseLensDistortion(ToString(model)), model);
  }
  EXPECT_FALSE(ParseLensDistortion("rational_polynomial").has_value());
  std::string error;
  EXPECT_TRUE(BrownConrady().Check(&error)) << error;
  PinholeCamera bad = Equidistant();
  bad.coefficients[4] = 0.1;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_NE(error.find("k1..k4"), std::string::npos) << error;
  bad = PinholeCamera();
  bad.fy = 0;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_NE(error.find("fx/fy"), std::string::npos) << error;
}

}  // namespace
}  // namespace lkcalib
