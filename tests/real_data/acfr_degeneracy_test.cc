// A real capture from another team (../shared/data/real/acfr_2d_lidar_camera, see its
// README): a chessboard on a wall seen by a camera and a 2-D lidar, the board turning
// only about the vertical axis. Its plane normals do not span 3-D, so a full 6-DoF
// calibration is degenerate: `calibrate` must name the unobservable directions instead
// of printing a number. Skips when the shared folder is absent.
#include <gtest/gtest.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "lkcalib/calib/observability.h"
#include "lkcalib/common/error.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> SortedFiles(const fs::path& folder, const std::string& extension) {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() == extension) files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The board plane in the camera frame from the chessboard's pose (solvePnP with the
// original authors' intrinsics and distortion); 8 x 11 inner corners, 19 mm squares.
std::optional<Plane> BoardPlane(const std::string& image_path) {
  const cv::Mat image = cv::imread(image_path, cv::IMREAD_GRAYSCALE);
  if (image.empty()) return std::nullopt;
  const cv::Size pattern(11, 8);
  std::vector<cv::Point2f> corners;
  if (!cv::findChessboardCorners(image, pattern, corners)) return std::nullopt;
  cv::cornerSubPix(image, corners, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 1e-3));
  std::vector<cv::Point3f> board;
  for (int r = 0; r < pattern.height; ++r) {
    for (int c = 0; c < pattern.width; ++c) board.emplace_back(0.019f * c, 0.019f * r, 0.0f);
  }
  const cv::Mat k = (cv::Mat_<double>(3, 3) << 519.26845842, 0, 331.11197675, 0, 518.89359517,
                     229.43433605, 0, 0, 1);
  const cv::Mat distortion =
      (cv::Mat_<double>(1, 5) << 0.11418155, 0.19343114, -0.00268067, 0.00371577, -1.09539701);
  cv::Mat rvec, tvec;
  if (!cv::solvePnP(board, corners, k, distortion, rvec, tvec)) return std::nullopt;
  cv::Mat rotation;
  cv::Rodrigues(rvec, rotation);
  const Eigen::Vector3d normal(rotation.at<double>(0, 2), rotation.at<double>(1, 2),
                               rotation.at<double>(2, 2));
  const Eigen::Vector3d origin(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  return Plane{normal, normal.dot(origin)}.Canonical();
}

// The wall's laser points in front of the lidar: the main line of the forward returns
// ((0, 0, 0) are missing returns).
std::vector<Eigen::Vector2d> WallPoints(const std::string& pcd_path) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::PointXYZ>::Ptr front(new pcl::PointCloud<pcl::PointXYZ>);
  if (pcl::io::loadPCDFile<pcl::PointXYZ>(pcd_path, *cloud) != 0) return {};
  for (const pcl::PointXYZ& p : *cloud) {
    if (p.x > 0.1f && std::abs(p.y) < p.x) front->push_back(p);  // within +-45 deg ahead
  }
  pcl::SACSegmentation<pcl::PointXYZ> segmentation;
  segmentation.setModelType(pcl::SACMODEL_LINE);
  segmentation.setMethodType(pcl::SAC_RANSAC);
  segmentation.setDistanceThreshold(0.02);
  segmentation.setInputCloud(front);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  segmentation.segment(inliers, coefficients);
  std::vector<Eigen::Vector2d> points;
  for (int i : inliers.indices) points.emplace_back((*front)[i].x, (*front)[i].y);
  return points;
}

TEST(AcfrRealData, BoardTurningAboutTheVerticalIsRefusedAsDegenerate) {
  const fs::path folder =
      fs::path(LKCALIB_SOURCE_DIR) / ".." / "shared" / "data" / "real" / "acfr_2d_lidar_camera";
  if (!fs::is_directory(folder)) GTEST_SKIP() << folder << " is absent: real-data test skipped";
  const std::vector<std::string> images = SortedFiles(folder / "images", ".png");
  const std::vector<std::string> scans = SortedFiles(folder / "lasers", ".pcd");
  ASSERT_EQ(images.size(), scans.size());
  std::vector<PoseObservation> observations;
  for (size_t j = 0; j < images.size(); ++j) {
    const std::optional<Plane> plane = BoardPlane(images[j]);
    ASSERT_TRUE(plane.has_value()) << images[j] << ": chessboard not found";
    PoseObservation pose;
    pose.id = static_cast<int>(j);
    pose.plane_in_camera = *plane;
    pose.points_in_laser = WallPoints(scans[j]);
    ASSERT_GT(pose.points_in_laser.size(), 20u) << scans[j];
    observations.push_back(pose);
  }
  ASSERT_EQ(observations.size(), 5u);
  ObservabilityOptions options;
  options.source = "acfr_2d_lidar_camera";
  try {
    CheckObservability(observations, options);
    FAIL() << "a board turning only about the vertical axis must be refused";
  } catch (const InputError& e) {
    const std::string message = e.what();
    std::cout << message << "\n";
    EXPECT_NE(message.find("unobservable"), std::string::npos) << message;
    EXPECT_NE(message.find("translation along"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace lkcalib
