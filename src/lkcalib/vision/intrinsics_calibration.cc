#include "lkcalib/vision/intrinsics_calibration.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <iomanip>
#include <opencv2/calib3d.hpp>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/geometry/rigid_transform.h"

namespace lkcalib {

namespace {

struct View {
  std::vector<Eigen::Vector3d> board;
  std::vector<Eigen::Vector2d> pixels;
  RigidTransform camera_from_board;
};

// The intrinsic parameters as a vector: fx fy cx cy and the model's coefficients.
std::vector<double> Parameters(const PinholeCamera& camera) {
  std::vector<double> p = {camera.fx, camera.fy, camera.cx, camera.cy};
  for (int k = 0; k < CoefficientCount(camera.distortion); ++k)
    p.push_back(camera.coefficients[static_cast<size_t>(k)]);
  return p;
}

PinholeCamera WithParameters(PinholeCamera camera, const std::vector<double>& p) {
  camera.fx = p[0], camera.fy = p[1], camera.cx = p[2], camera.cy = p[3];
  for (size_t k = 4; k < p.size(); ++k) camera.coefficients[k - 4] = p[k];
  return camera;
}

// 1-sigma of the intrinsics: s^2 (J^T J)^-1 over intrinsics and every view's pose, J by
// central differences of the model's projection, s^2 the residuals' variance.
std::vector<double> StandardDeviations(const PinholeCamera& camera,
                                       const std::vector<View>& views) {
  const std::vector<double> p0 = Parameters(camera);
  const int ni = static_cast<int>(p0.size());
  const int n = ni + 6 * static_cast<int>(views.size());
  int rows = 0;
  for (const View& v : views) rows += 2 * static_cast<int>(v.board.size());
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(rows, n);
  double sum = 0.0;
  int row = 0;
  for (size_t v = 0; v < views.size(); ++v) {
    const View& view = views[v];
    for (size_t i = 0; i < view.board.size(); ++i, row += 2) {
      const auto project = [&](const std::vector<double>& p, const Eigen::Matrix<double, 6, 1>& d) {
        RigidTransform pose = view.camera_from_board;
        pose.rotation = ExpRotation(d.head<3>()) * pose.rotation;
        pose.translation += d.tail<3>();
        return WithParameters(camera, p).Project(pose * view.board[i]);
      };
      const Eigen::Matrix<double, 6, 1> zero = Eigen::Matrix<double, 6, 1>::Zero();
      sum += (project(p0, zero) - view.pixels[i]).squaredNorm();
      for (int k = 0; k < ni; ++k) {
        const double h = 1e-6 * std::max(1.0, std::abs(p0[static_cast<size_t>(k)]));
        std::vector<double> plus = p0, minus = p0;
        plus[static_cast<size_t>(k)] += h, minus[static_cast<size_t>(k)] -= h;
        jacobian.block<2, 1>(row, k) = (project(plus, zero) - project(minus, zero)) / (2 * h);
      }
      for (int k = 0; k < 6; ++k) {
        Eigen::Matrix<double, 6, 1> plus = zero, minus = zero;
        plus[k] = 1e-7, minus[k] = -1e-7;
        jacobian.block<2, 1>(row, ni + 6 * static_cast<int>(v) + k) =
            (project(p0, plus) - project(p0, minus)) / 2e-7;
      }
    }
  }
  const Eigen::MatrixXd information = jacobian.transpose() * jacobian;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(information);
  std::vector<double> sd(static_cast<size_t>(ni), INFINITY);
  if (!lu.isInvertible() || rows <= n) return sd;
  const Eigen::MatrixXd covariance = (sum / (rows - n)) * lu.inverse();
  for (int k = 0; k < ni; ++k)
    sd[static_cast<size_t>(k)] = std::sqrt(std::max(0.0, covariance(k, k)));
  return sd;
}

}  // namespace

IntrinsicsResult CalibrateIntrinsics(const std::vector<BoardDetection>& detections,
                                     const std::vector<int>& ids, const BoardTarget& target,
                                     int width, int height, LensDistortion model,
                                     const std::string& source) {
  const std::vector<Eigen::Vector3d> points = target.Points();
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  std::vector<int> used;
  std::vector<View> views;
  for (size_t v = 0; v < detections.size(); ++v) {
    if (!detections[v].found) continue;
    object.emplace_back(), image.emplace_back(), views.emplace_back();
    for (size_t i = 0; i < detections[v].ids.size(); ++i) {
      const Eigen::Vector3d& p = points[static_cast<size_t>(detections[v].ids[i])];
      object.back().emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f);
      image.back().emplace_back(static_cast<float>(detections[v].pixels[i].x()),
                                static_cast<float>(detections[v].pixels[i].y()));
      views.back().board.push_back(p);
      views.back().pixels.push_back(detections[v].pixels[i]);
    }
    used.push_back(ids[v]);
  }
  if (views.size() < 3)
    throw InputError(source + ": poses: " + std::to_string(views.size()) +
                     " views with the board found, at least 3 needed for intrinsics");
  IntrinsicsResult result;
  result.camera.width = width, result.camera.height = height;
  result.camera.distortion = model;
  cv::Mat k = cv::Mat::eye(3, 3, CV_64F), d;
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    if (model == LensDistortion::kEquidistant) {
      // The fisheye module wants 1 x N two- and three-channel points, in double.
      std::vector<std::vector<cv::Point3d>> object_d;
      std::vector<std::vector<cv::Point2d>> image_d;
      for (size_t v = 0; v < object.size(); ++v) {
        object_d.emplace_back(object[v].begin(), object[v].end());
        image_d.emplace_back(image[v].begin(), image[v].end());
      }
      d = cv::Mat::zeros(4, 1, CV_64F);
      result.rms_px = cv::fisheye::calibrate(
          object_d, image_d, cv::Size(width, height), k, d, rvecs, tvecs,
          cv::fisheye::CALIB_RECOMPUTE_EXTRINSIC | cv::fisheye::CALIB_FIX_SKEW,
          cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12));
    } else {
      d = cv::Mat::zeros(5, 1, CV_64F);
      result.rms_px = cv::calibrateCamera(
          object, image, cv::Size(width, height), k, d, rvecs, tvecs, 0,
          cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12));
    }
  } catch (const cv::Exception& e) {
    throw InputError(source + ": OpenCV could not calibrate from these views: " + e.what());
  }
  result.camera.fx = k.at<double>(0, 0), result.camera.fy = k.at<double>(1, 1);
  result.camera.cx = k.at<double>(0, 2), result.camera.cy = k.at<double>(1, 2);
  for (int c = 0; c < CoefficientCount(model); ++c)
    result.camera.coefficients[static_cast<size_t>(c)] = d.at<double>(c);
  std::string error;
  if (!result.camera.Check(&error) || !std::isfinite(result.rms_px))
    throw InputError(source + ": calibration gave no usable camera: " + error);
  // Per view: its pose, rms and tilt; the cells of a 3 x 3 grid its points fall in.
  bool covered[3][3] = {};
  double largest_tilt = 0.0;
  for (size_t v = 0; v < views.size(); ++v) {
    cv::Mat rotation;
    cv::Rodrigues(rvecs[v], rotation);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c)
        views[v].camera_from_board.rotation(r, c) = rotation.at<double>(r, c);
      views[v].camera_from_board.translation[r] = tvecs[v].at<double>(r);
    }
    IntrinsicsView summary;
    summary.id = used[v];
    summary.points = static_cast<int>(views[v].board.size());
    double sum = 0.0;
    for (size_t i = 0; i < views[v].board.size(); ++i) {
      const Eigen::Vector2d& pixel = views[v].pixels[i];
      sum += (result.camera.Project(views[v].camera_from_board * views[v].board[i]) - pixel)
                 .squaredNorm();
      const int gx = std::clamp(static_cast<int>(3 * pixel.x() / width), 0, 2);
      const int gy = std::clamp(static_cast<int>(3 * pixel.y() / height), 0, 2);
      covered[gy][gx] = true;
    }
    summary.rms_px = std::sqrt(sum / summary.points);
    summary.tilt_deg =
        std::acos(std::min(1.0, std::abs(views[v].camera_from_board.rotation(2, 2)))) * 180.0 /
        M_PI;
    largest_tilt = std::max(largest_tilt, summary.tilt_deg);
    result.views.push_back(summary);
  }
  result.std_dev = StandardDeviations(result.camera, views);
  static const char* kCells[3][3] = {{"top-left corner", "top edge", "top-right corner"},
                                     {"left edge", "centre", "right edge"},
                                     {"bottom-left corner", "bottom edge", "bottom-right corner"}};
  std::string missing;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      if (!covered[r][c]) missing += (missing.empty() ? "" : ", ") + std::string(kCells[r][c]);
    }
  }
  if (!missing.empty())
    result.warnings.push_back("no board point in the image's " + missing +
                              ": the distortion there is extrapolated; hold the board there too");
  if (largest_tilt < 20.0) {
    std::ostringstream w;
    w << "no view tilted more than " << std::fixed << std::setprecision(0) << largest_tilt
      << " deg from facing the camera: the focal length trades against the distance; tilt the "
         "board 30-45 deg in some views";
    result.warnings.push_back(w.str());
  }
  if (views.size() < 10)
    result.warnings.push_back(std::to_string(views.size()) +
                              " views: 10 to 20 give stable intrinsics");
  return result;
}

std::string FormatIntrinsics(const IntrinsicsResult& result) {
  std::ostringstream out;
  const PinholeCamera& c = result.camera;
  out << std::fixed << std::setprecision(3);
  const char* names[] = {"fx", "fy", "cx", "cy", "k1", "k2", "k3", "k4"};
  const char* brown[] = {"fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3"};
  const std::vector<double> values = Parameters(c);
  for (size_t i = 0; i < values.size(); ++i) {
    const char* name = c.distortion == LensDistortion::kEquidistant ? names[i] : brown[i];
    out << "  " << std::setw(2) << name << " = " << std::setprecision(i < 4 ? 3 : 6) << values[i]
        << " +- " << result.std_dev[i] << (i < 4 ? " px" : "") << "\n";
  }
  out << std::setprecision(3) << "reprojection rms " << result.rms_px << " px over "
      << result.views.size() << " views\n";
  for (const IntrinsicsView& view : result.views) {
    out << "  pose " << std::setw(3) << view.id << ": " << view.points << " points, rms "
        << view.rms_px << " px, tilt " << std::setprecision(1) << view.tilt_deg << " deg\n"
        << std::setprecision(3);
  }
  for (const std::string& warning : result.warnings) out << "warning: " << warning << "\n";
  return out.str();
}

}  // namespace lkcalib
