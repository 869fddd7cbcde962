// Images of calibration boards for tests: a board's printed face (a function of the
// board-frame point, metres, giving a grey level) seen by a camera at a known pose,
// rendered pixel by pixel through PinholeCamera's model with 3 x 3 samples a pixel (the
// area a pixel integrates), on a mid-grey background. No Embree: the board is the only
// surface.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <opencv2/aruco/charuco.hpp>

#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/io/target.h"
#include "lkcalib/sensor/color_image.h"
#include "lkcalib/sensor/pinhole_camera.h"

namespace lkcalib::testing {

using BoardFace = std::function<double(double x, double y)>;  // 0 black .. 1 white; < 0 off

inline ColorImage RenderBoard(const PinholeCamera& camera, const RigidTransform& camera_from_board,
                              const BoardFace& face) {
  ColorImage image;
  image.width = camera.width, image.height = camera.height;
  image.rgb.assign(static_cast<size_t>(camera.width * camera.height * 3), 0);
  const Eigen::Vector3d normal = camera_from_board.rotation.col(2);
  const double offset = normal.dot(camera_from_board.translation);
  const RigidTransform board_from_camera = camera_from_board.Inverse();
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      double sum = 0.0;
      for (int s = 0; s < 9; ++s) {
        const Eigen::Vector2d pixel(u + (s % 3 - 1) / 3.0, v + (s / 3 - 1) / 3.0);
        double value = 0.5;
        const std::optional<Eigen::Vector3d> ray = camera.Unproject(pixel);
        if (ray && std::abs(normal.dot(*ray)) > 1e-9) {
          const double depth = offset / normal.dot(*ray);
          if (depth > 0.0) {
            const Eigen::Vector3d p = board_from_camera * (depth * *ray);
            const double level = face(p.x(), p.y());
            if (level >= 0.0) value = level;
          }
        }
        sum += value;
      }
      const auto grey =
          static_cast<std::uint8_t>(std::lround(255.0 * 0.1 + 255.0 * 0.8 * sum / 9.0));
      const size_t i = static_cast<size_t>(v * camera.width + u) * 3;
      image.rgb[i] = image.rgb[i + 1] = image.rgb[i + 2] = grey;
    }
  }
  return image;
}

// A chessboard of rows x cols inner corners, the corner (0, 0) first, with a white margin
// of one square.
inline BoardFace ChessboardFace(const BoardTarget& target) {
  return [target](double x, double y) {
    const double s = target.square;
    const int i = static_cast<int>(std::floor(x / s)) + 1,
              j = static_cast<int>(std::floor(y / s)) + 1;
    if (i < -1 || j < -1 || i > target.cols + 1 || j > target.rows + 1) return -1.0;
    if (i < 0 || j < 0 || i > target.cols || j > target.rows) return 1.0;
    return (i + j) % 2 == 0 ? 0.0 : 1.0;
  };
}

// A face from an image of the board's area, `pitch` metres a texel, nearest texel; white
// for `margin` metres around it. Row 0 is at board y = 0 (OpenCV's ChArUco drawing), or
// with `y_up` at the board's top, y = height (Kalibr's aprilgrid).
inline BoardFace TextureFace(const cv::Mat& texture, double pitch, double margin, bool y_up) {
  return [texture, pitch, margin, y_up](double x, double y) {
    const double width = texture.cols * pitch, height = texture.rows * pitch;
    if (x < -margin || y < -margin || x > width + margin || y > height + margin) return -1.0;
    const int c = static_cast<int>(std::floor(x / pitch));
    const int row = static_cast<int>(std::floor(y / pitch));
    const int r = y_up ? texture.rows - 1 - row : row;
    if (c < 0 || r < 0 || c >= texture.cols || r >= texture.rows) return 1.0;
    return texture.at<std::uint8_t>(r, c) / 255.0;
  };
}

// OpenCV's drawing of a ChArUco board, `texels` a square.
inline cv::Mat CharucoTexture(const BoardTarget& target, int texels) {
  const cv::Ptr<cv::aruco::CharucoBoard> board =
      cv::aruco::CharucoBoard::create(target.cols, target.rows, static_cast<float>(target.square),
                                      static_cast<float>(target.marker),
                                      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50));
  cv::Mat texture;
  board->draw(cv::Size(target.cols * texels, target.rows * texels), texture, 0, 1);
  return texture;
}

// The camera's pose looking at the board's centre from `distance`, turned by yaw (about
// the camera's y) and pitch (about its x), rad. A board whose frame has y up on the print
// (`y_up`: Kalibr's aprilgrid) has its z towards the viewer: seen
// from the front, it is turned 180 deg about x.
inline RigidTransform LookAtBoard(const Eigen::Vector2d& centre, double distance, double yaw,
                                  double pitch, double roll = 0.0, bool y_up = false) {
  Eigen::Matrix3d turn = (Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()) *
                          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
                          Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()))
                             .toRotationMatrix();
  if (y_up) turn = turn * Eigen::Vector3d(1, -1, -1).asDiagonal();
  RigidTransform camera_from_board;
  camera_from_board.rotation = turn;
  camera_from_board.translation =
      Eigen::Vector3d(0, 0, distance) - turn * Eigen::Vector3d(centre.x(), centre.y(), 0.0);
  return camera_from_board;
}

}  // namespace lkcalib::testing
