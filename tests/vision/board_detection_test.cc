// Boards rendered through a distorted camera at known poses (testing/board_images.h), found
// by DetectBoard, and their pose recovered by EstimateBoardPose: the points' ids are the
// target's, so the pose is right only when the detector's ids map onto Points() as
// documented.
#include "lkcalib/vision/board_detection.h"

#include <gtest/gtest.h>

#include "lkcalib/vision/aprilgrid_detection.h"
#include "lkcalib/vision/board_pose.h"
#include "testing/board_images.h"

namespace lkcalib {
namespace {

PinholeCamera DistortedCamera() {
  PinholeCamera camera;
  camera.width = 640, camera.height = 480;
  camera.fx = 612.0, camera.fy = 609.0, camera.cx = 327.0, camera.cy = 236.0;
  camera.distortion = LensDistortion::kBrownConrady;
  camera.coefficients = {-0.21, 0.08, 0.0007, -0.0004, 0.0};
  return camera;
}

// `rms_px`: saddle corners refined by cornerSubPix come within 0.2 px on these images,
// libapriltag's tag corners within 0.3 px.
void ExpectPose(const BoardDetection& detection, const BoardTarget& target,
                const PinholeCamera& camera, const RigidTransform& truth, bool symmetric,
                double rms_px = 0.2) {
  ASSERT_TRUE(detection.found) << detection.problem;
  const BoardPose pose = EstimateBoardPose(detection, target, camera);
  ASSERT_TRUE(pose.ok) << pose.problem;
  EXPECT_LT(pose.rms_px, rms_px);
  // The plane is the same whichever end a symmetric board was read from.
  const Plane plane =
      Plane{truth.rotation.col(2), truth.rotation.col(2).dot(truth.translation)}.Canonical();
  EXPECT_GT(pose.plane_in_camera.normal.dot(plane.normal), std::cos(0.5 * M_PI / 180.0));
  EXPECT_NEAR(pose.plane_in_camera.distance, plane.distance, 0.002);
  if (!symmetric) {
    EXPECT_LT((pose.camera_from_board.translation - truth.translation).norm(), 0.003);
  }
  // The stated 1-sigma is small but not zero.
  EXPECT_GT(pose.distance_sigma, 0.0);
  EXPECT_LT(pose.distance_sigma, 0.002);
}

TEST(BoardDetection, ChessboardThroughADistortedLens) {
  BoardTarget target;
  target.rows = 6, target.cols = 8, target.square = 0.04;
  const PinholeCamera camera = DistortedCamera();
  for (const auto& [yaw, pitch] : {std::pair{0.0, 0.0}, {0.5, 0.2}, {-0.4, -0.35}}) {
    const RigidTransform truth = testing::LookAtBoard({0.14, 0.1}, 0.9, yaw, pitch, 0.1);
    const ColorImage image = testing::RenderBoard(camera, truth, testing::ChessboardFace(target));
    const BoardDetection detection = DetectBoard(image, target);
    EXPECT_EQ(detection.ids.size(), 48u);
    ExpectPose(detection, target, camera, truth, true);
  }
}

TEST(BoardDetection, NoBoardIsReportedNotFound) {
  BoardTarget target;
  target.rows = 6, target.cols = 8, target.square = 0.04;
  ColorImage grey;
  grey.width = 320, grey.height = 240;
  grey.rgb.assign(320 * 240 * 3, 128);
  const BoardDetection detection = DetectBoard(grey, target);
  EXPECT_FALSE(detection.found);
  EXPECT_NE(detection.problem.find("8x6"), std::string::npos) << detection.problem;
}

TEST(BoardDetection, CharucoCornersCarryTheBoardsIds) {
  BoardTarget target;
  target.kind = BoardTarget::Kind::kCharuco;
  target.rows = 5, target.cols = 7, target.square = 0.04, target.marker = 0.02;
  target.dictionary = "DICT_4X4_50";
  const PinholeCamera camera = DistortedCamera();
  const testing::BoardFace face =
      testing::TextureFace(testing::CharucoTexture(target, 60), target.square / 60, 0.02, false);
  for (const auto& [yaw, pitch] : {std::pair{0.0, 0.0}, {0.45, -0.25}}) {
    const RigidTransform truth = testing::LookAtBoard({0.14, 0.1}, 0.8, yaw, pitch);
    const BoardDetection detection = DetectBoard(testing::RenderBoard(camera, truth, face), target);
    EXPECT_GE(detection.ids.size(), 22u);  // of 24: a corner too close to a marker is left out
    ExpectPose(detection, target, camera, truth, false);
  }
  // A corner of the board covered: the rest is still found, with their own ids.
  const RigidTransform truth = testing::LookAtBoard({0.14, 0.1}, 0.8, 0.2, 0.1);
  const testing::BoardFace covered = [&](double x, double y) {
    return x < 0.1 && y < 0.1 ? 0.5 : face(x, y);
  };
  const BoardDetection part = DetectBoard(testing::RenderBoard(camera, truth, covered), target);
  EXPECT_LT(part.ids.size(), 24u);
  ExpectPose(part, target, camera, truth, false);
}

#ifdef LKCALIB_HAVE_APRILTAG
// Kalibr's aprilgrid as DrawAprilgrid draws it (6 texels a bit), as an OpenCV image.
cv::Mat AprilgridTexture(const BoardTarget& target, int scale) {
  const GreyPicture picture = DrawAprilgrid(target, scale);
  return cv::Mat(picture.rows, picture.cols, CV_8UC1,
                 const_cast<std::uint8_t*>(picture.pixels.data()))
      .clone();
}

TEST(BoardDetection, AprilgridInKalibrsLayout) {
  BoardTarget target;
  target.kind = BoardTarget::Kind::kAprilgrid;
  target.rows = 4, target.cols = 5, target.tag = 0.04, target.spacing = 0.25;
  target.dictionary = "tag36h11";
  const PinholeCamera camera = DistortedCamera();
  const cv::Mat texture = AprilgridTexture(target, 6);
  const testing::BoardFace face = testing::TextureFace(texture, target.tag / (8 * 6), 0.02, true);
  for (const auto& [yaw, pitch] : {std::pair{0.0, 0.0}, {-0.4, 0.3}}) {
    const RigidTransform truth = testing::LookAtBoard({0.12, 0.095}, 0.7, yaw, pitch, 0.0, true);
    const BoardDetection detection = DetectBoard(testing::RenderBoard(camera, truth, face), target);
    EXPECT_EQ(detection.ids.size(), 80u);
    ExpectPose(detection, target, camera, truth, false, 0.3);
  }
}
#else
TEST(BoardDetection, AprilgridNeedsLibapriltag) {
  EXPECT_FALSE(CanDetect(BoardTarget::Kind::kAprilgrid));
}
#endif

}  // namespace
}  // namespace lkcalib
