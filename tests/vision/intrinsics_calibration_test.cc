// Intrinsics from rendered views of a chessboard through a distorted camera whose
// parameters the test knows (testing/board_images.h): recovered within the issue's
// tolerances, the standard deviations against OpenCV's own, and the coverage warnings.
#include "lkcalib/vision/intrinsics_calibration.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <random>

#include "testing/board_images.h"

namespace lkcalib {
namespace {

PinholeCamera Truth() {
  PinholeCamera camera;
  camera.width = 640, camera.height = 480;
  camera.fx = 588.0, camera.fy = 591.5, camera.cx = 331.2, camera.cy = 228.7;
  camera.distortion = LensDistortion::kBrownConrady;
  camera.coefficients = {-0.18, 0.06, 0.0009, -0.0006, 0.0};
  return camera;
}

BoardTarget Board() {
  BoardTarget target;
  target.rows = 6, target.cols = 9, target.square = 0.03;
  return target;
}

// Views over the whole image, tilted up to 40 deg: the board centre is put at a pixel of
// a 4 x 3 grid, at 0.55-0.8 m.
std::vector<BoardDetection> Views(const PinholeCamera& camera, const BoardTarget& target,
                                  bool centre_only, std::vector<int>* ids) {
  std::mt19937_64 generator(11);
  std::uniform_real_distribution<double> tilt(-0.6, 0.6), distance(0.55, 0.8);
  std::vector<BoardDetection> detections;
  const Eigen::Vector2d centre(0.5 * target.square * (target.cols - 1),
                               0.5 * target.square * (target.rows - 1));
  for (int k = 0; k < 14; ++k) {
    RigidTransform pose = testing::LookAtBoard(centre, distance(generator), tilt(generator),
                                               tilt(generator), 0.3 * tilt(generator));
    const double u = centre_only ? 0.5 : 0.22 + 0.56 * (k % 4) / 3.0;
    const double v = centre_only ? 0.5 : 0.25 + 0.5 * ((k / 4) % 3) / 2.0;
    const Eigen::Vector3d ray = *camera.Unproject({u * camera.width, v * camera.height});
    pose.translation =
        pose.translation.z() * ray - pose.rotation * Eigen::Vector3d(centre.x(), centre.y(), 0);
    const BoardDetection detection =
        DetectBoard(testing::RenderBoard(camera, pose, testing::ChessboardFace(target)), target);
    if (!detection.found) continue;
    detections.push_back(detection);
    ids->push_back(k);
  }
  return detections;
}

TEST(IntrinsicsCalibration, RecoversAKnownCamera) {
  const PinholeCamera truth = Truth();
  const BoardTarget target = Board();
  std::vector<int> ids;
  const std::vector<BoardDetection> views = Views(truth, target, false, &ids);
  ASSERT_GE(views.size(), 12u);
  const IntrinsicsResult result =
      CalibrateIntrinsics(views, ids, target, 640, 480, LensDistortion::kBrownConrady, "test");
  EXPECT_NEAR(result.camera.fx / truth.fx, 1.0, 0.005);
  EXPECT_NEAR(result.camera.fy / truth.fy, 1.0, 0.005);
  EXPECT_NEAR(result.camera.cx, truth.cx, 1.0);
  EXPECT_NEAR(result.camera.cy, truth.cy, 1.0);
  EXPECT_NEAR(result.camera.coefficients[0], truth.coefficients[0], 0.02);
  EXPECT_LT(result.rms_px, 0.2);
  for (const IntrinsicsView& view : result.views) EXPECT_LT(view.rms_px, 0.3) << view.id;
  // Our standard deviations and OpenCV's (calibrateCamera's stdDeviationsIntrinsics).
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  const std::vector<Eigen::Vector3d> points = target.Points();
  for (const BoardDetection& view : views) {
    object.emplace_back(), image.emplace_back();
    for (size_t i = 0; i < view.ids.size(); ++i) {
      const Eigen::Vector3d& p = points[static_cast<size_t>(view.ids[i])];
      object.back().emplace_back(p.x(), p.y(), 0.0);
      image.back().emplace_back(view.pixels[i].x(), view.pixels[i].y());
    }
  }
  cv::Mat k, d, sd_intrinsics, sd_extrinsics, per_view;
  std::vector<cv::Mat> rvecs, tvecs;
  cv::calibrateCamera(object, image, cv::Size(640, 480), k, d, rvecs, tvecs, sd_intrinsics,
                      sd_extrinsics, per_view);
  // OpenCV divides the squared residual norms by (points - parameters), not by
  // (2 points - parameters), the residual coordinates less the parameters: its sigmas are
  // sqrt((2N - p) / (N - p)) = about 1.4 times the least-squares ones, which are ours.
  int n = 0;
  for (const BoardDetection& view : views) n += static_cast<int>(view.ids.size());
  const double p = 9 + 6 * static_cast<double>(views.size());
  const double opencv_factor = std::sqrt((2.0 * n - p) / (n - p));
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(
        result.std_dev[static_cast<size_t>(i)] * opencv_factor / sd_intrinsics.at<double>(i), 1.0,
        0.05)
        << i;
  }
  EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();
}

TEST(IntrinsicsCalibration, SaysWhatTheViewsDoNotCover) {
  const PinholeCamera truth = Truth();
  const BoardTarget target = Board();
  std::vector<int> ids;
  const std::vector<BoardDetection> views = Views(truth, target, true, &ids);
  const IntrinsicsResult result =
      CalibrateIntrinsics(views, ids, target, 640, 480, LensDistortion::kBrownConrady, "test");
  ASSERT_FALSE(result.warnings.empty());
  EXPECT_NE(result.warnings.front().find("top-left corner"), std::string::npos)
      << result.warnings.front();
  const std::string text = FormatIntrinsics(result);
  EXPECT_NE(text.find("warning: no board point in the image's top-left corner"), std::string::npos)
      << text;
}

}  // namespace
}  // namespace lkcalib
