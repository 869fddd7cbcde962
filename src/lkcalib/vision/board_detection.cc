#include "lkcalib/vision/board_detection.h"

#include <algorithm>
#include <cmath>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "lkcalib/vision/aprilgrid_detection.h"

namespace lkcalib {

namespace {

cv::Mat GreyMat(const ColorImage& image, std::vector<std::uint8_t>* storage) {
  *storage = image.Grey();
  return cv::Mat(image.height, image.width, CV_8UC1, storage->data());
}

// Refines chessboard corners in place with a window of half the smallest spacing between
// neighbours (`neighbour_pairs`, index pairs of adjacent points), 2 to 11 px a side.
void RefineCorners(const cv::Mat& grey, const std::vector<std::pair<int, int>>& neighbour_pairs,
                   std::vector<cv::Point2f>* corners, int fixed_half = 0) {
  double spacing = 1e9;
  for (const auto& [a, b] : neighbour_pairs)
    spacing = std::min(spacing, static_cast<double>(cv::norm((*corners)[a] - (*corners)[b])));
  const int half = fixed_half > 0
                       ? fixed_half
                       : std::clamp(static_cast<int>(std::min(spacing * 0.5, 12.0)) - 1, 2, 11);
  cv::cornerSubPix(grey, *corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 0.01));
}

BoardDetection DetectChessboard(const cv::Mat& grey, const BoardTarget& target,
                                int corner_window_px) {
  BoardDetection detection;
  const cv::Size pattern(target.cols, target.rows);
  std::vector<cv::Point2f> corners;
  bool found = cv::findChessboardCorners(
      grey, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
  if (found) {
    std::vector<std::pair<int, int>> pairs;
    for (int r = 0; r < target.rows; ++r) {
      for (int c = 0; c + 1 < target.cols; ++c)
        pairs.emplace_back(r * target.cols + c, r * target.cols + c + 1);
    }
    RefineCorners(grey, pairs, &corners, corner_window_px);
  } else {
    // The sector-based detector is sub-pixel accurate by itself.
    found = cv::findChessboardCornersSB(grey, pattern, corners,
                                        cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE);
  }
  if (!found) {
    detection.problem = "no " + std::to_string(target.cols) + "x" + std::to_string(target.rows) +
                        " chessboard (inner corners) found";
    return detection;
  }
  detection.found = true;
  for (size_t i = 0; i < corners.size(); ++i) {
    detection.ids.push_back(static_cast<int>(i));
    detection.pixels.emplace_back(corners[i].x, corners[i].y);
  }
  return detection;
}

BoardDetection DetectCharuco(const cv::Mat& grey, const BoardTarget& target) {
  BoardDetection detection;
  const int index = ArucoDictionaryIndex(target.dictionary);
  if (index < 0) {
    detection.problem = "dictionary " + target.dictionary + " is not one of OpenCV's";
    return detection;
  }
  const cv::Ptr<cv::aruco::Dictionary> dictionary =
      cv::aruco::getPredefinedDictionary(static_cast<cv::aruco::PREDEFINED_DICTIONARY_NAME>(index));
  const cv::Ptr<cv::aruco::CharucoBoard> board =
      cv::aruco::CharucoBoard::create(target.cols, target.rows, static_cast<float>(target.square),
                                      static_cast<float>(target.marker), dictionary);
  const cv::Ptr<cv::aruco::DetectorParameters> parameters = cv::aruco::DetectorParameters::create();
  // The markers' corners only predict the chessboard corners, which are refined below: a
  // sub-pixel refinement of the markers' own corners would pull them onto the chessboard
  // saddle next to them once the white gap is narrower than its window (3 px at 2.4 m).
  parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
  std::vector<std::vector<cv::Point2f>> markers, rejected;
  std::vector<int> marker_ids;
  cv::aruco::detectMarkers(grey, dictionary, markers, marker_ids, parameters, rejected);
  if (!marker_ids.empty())
    cv::aruco::refineDetectedMarkers(grey, board, markers, marker_ids, rejected);
  // Each inner chessboard corner touches two marker squares; with both markers found, it is
  // predicted by each marker's homography (the board's marker corners to their pixels),
  // the two predictions averaged, then refined by cornerSubPix in a window clear of the markers'
  // own corners. (OpenCV 4.6's interpolateCornersCharuco does the same with its own windows; on
  // rendered boards its corners sat half a pixel off and, seen at 25 deg, one jumped 8 px to a
  // marker corner.)
  const std::vector<cv::Point3f>& board_corners = board->chessboardCorners;
  std::vector<cv::Point2f> sums(board_corners.size(), cv::Point2f(0, 0));
  std::vector<int> counts(board_corners.size(), 0);
  const float reach = 0.75f * static_cast<float>(target.square);  // corner to square centre: 0.71
  for (size_t m = 0; m < marker_ids.size(); ++m) {
    const auto it = std::find(board->ids.begin(), board->ids.end(), marker_ids[m]);
    if (it == board->ids.end()) continue;
    const std::vector<cv::Point3f>& object =
        board->objPoints[static_cast<size_t>(it - board->ids.begin())];
    std::vector<cv::Point2f> plane;
    cv::Point2f centre(0, 0);
    for (const cv::Point3f& p : object)
      plane.emplace_back(p.x, p.y), centre += 0.25f * plane.back();
    const cv::Mat homography = cv::getPerspectiveTransform(plane, markers[m]);
    for (size_t k = 0; k < board_corners.size(); ++k) {
      const cv::Point2f corner(board_corners[k].x, board_corners[k].y);
      if (cv::norm(corner - centre) > reach) continue;
      std::vector<cv::Point2f> in{corner}, out;
      cv::perspectiveTransform(in, out, homography);
      sums[k] += out[0], ++counts[k];
    }
  }
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;
  for (size_t k = 0; k < board_corners.size(); ++k) {
    if (counts[k] < 2) continue;  // both of its marker squares seen (OpenCV's minMarkers)
    const cv::Point2f p = sums[k] / counts[k];
    if (p.x < 0 || p.y < 0 || p.x > grey.cols - 1 || p.y > grey.rows - 1) continue;
    ids.push_back(static_cast<int>(k)), corners.push_back(p);
  }
  if (static_cast<int>(ids.size()) < kMinBoardPoints) {
    detection.problem = std::to_string(marker_ids.size()) + " markers and " +
                        std::to_string(ids.size()) + " ChArUco corners found, at least " +
                        std::to_string(kMinBoardPoints) + " corners needed";
    return detection;
  }
  // Per corner, the window's half-side is 0.7 of the distance to the nearest marker corner
  // seen (foreshortening brings them closer than on the board): the saddle is the only
  // corner inside. A corner that moved more than half that distance, or ended nearer than
  // it to a marker corner, did not converge on the saddle: dropped.
  const auto nearest_marker_corner = [&markers](const cv::Point2f& p) {
    double nearest = 1e9;
    for (const auto& marker : markers) {
      for (const cv::Point2f& q : marker)
        nearest = std::min(nearest, static_cast<double>(cv::norm(q - p)));
    }
    return nearest;
  };
  std::vector<cv::Point2f> kept;
  std::vector<int> kept_ids;
  for (size_t i = 0; i < ids.size(); ++i) {
    const double nearest = nearest_marker_corner(corners[i]);
    const int half = std::min(static_cast<int>(0.7 * nearest), 11);
    if (half < 2) continue;
    std::vector<cv::Point2f> one{corners[i]};
    cv::cornerSubPix(grey, one, cv::Size(half, half), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 0.01));
    if (cv::norm(one[0] - corners[i]) > 0.5 * nearest ||
        nearest_marker_corner(one[0]) < 0.5 * nearest)
      continue;
    kept.push_back(one[0]), kept_ids.push_back(ids[i]);
  }
  corners.swap(kept), ids.swap(kept_ids);
  if (static_cast<int>(ids.size()) < kMinBoardPoints) {
    detection.problem = std::to_string(ids.size()) + " ChArUco corners refined, at least " +
                        std::to_string(kMinBoardPoints) + " needed";
    return detection;
  }
  // OpenCV numbers the inner corners row by row from the board's corner, as Points() does.
  std::vector<size_t> order(ids.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return ids[a] < ids[b]; });
  detection.found = true;
  for (size_t i : order) {
    detection.ids.push_back(ids[i]);
    detection.pixels.emplace_back(corners[i].x, corners[i].y);
  }
  return detection;
}

}  // namespace

bool CanDetect(BoardTarget::Kind kind) {
  return kind != BoardTarget::Kind::kAprilgrid || AprilgridDetectionAvailable();
}

BoardDetection DetectBoard(const ColorImage& image, const BoardTarget& target,
                           int corner_window_px) {
  std::vector<std::uint8_t> storage;
  const cv::Mat grey = GreyMat(image, &storage);
  try {
    switch (target.kind) {
      case BoardTarget::Kind::kChessboard:
        return DetectChessboard(grey, target, corner_window_px);
      case BoardTarget::Kind::kCharuco:
        return DetectCharuco(grey, target);
      case BoardTarget::Kind::kAprilgrid:
        break;
    }
  } catch (const cv::Exception& e) {  // a board OpenCV cannot look for: said, not thrown
    BoardDetection refused;
    refused.problem = std::string("OpenCV: ") + e.err;
    return refused;
  }
  BoardDetection detection;
  std::vector<AprilgridCorner> corners;
  if (!DetectAprilgrid(storage, image.width, image.height, target, &corners, &detection.problem))
    return detection;
  // libapriltag's corners are its edge fits' intersections (refine_edges); cornerSubPix on a
  // tag's outer corner, an L and not a saddle, made them worse on rendered grids.
  detection.found = true;
  for (const AprilgridCorner& corner : corners) {
    detection.ids.push_back(corner.id);
    detection.pixels.push_back(corner.pixel);
  }
  return detection;
}

void UseSerialOpenCv() { cv::setNumThreads(1); }

}  // namespace lkcalib
