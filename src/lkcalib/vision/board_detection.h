// A calibration board's points found in a colour image (io/target.h names the boards):
//  - chessboard: OpenCV's findChessboardCorners (adaptive threshold, normalised image; the
//    sector-based findChessboardCornersSB when it fails), then cornerSubPix with a window
//    of half the smallest corner spacing (at most 11 px), to 0.01 px;
//  - charuco: OpenCV's aruco module (contrib), detectMarkers and refineDetectedMarkers on
//    the board's dictionary; each inner corner whose two marker squares were both found is
//    predicted by their homographies and refined by cornerSubPix in a window that holds no
//    marker corner (OpenCV's "ChArUco detection" tutorial does this through
//    interpolateCornersCharuco, whose 4.6 corners were off by 0.5 px, one by 8 px);
//  - aprilgrid: libapriltag's detector (apriltag.h) on the family's tags, ids 0 ..
//    rows cols - 1 in Kalibr's layout (tag k at column k % cols, row k / cols), each tag's
//    four corners as its edge fits give them.
// Points come with the ids of BoardTarget::Points(), so that a detection is its own
// 2-D to 3-D correspondence list. A chessboard is symmetric: its detector may start from
// either end of the pattern (the board's frame turned 180 deg about its normal); the
// plane and the intrinsics do not depend on which.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lkcalib/io/target.h"
#include "lkcalib/sensor/color_image.h"

namespace lkcalib {

struct BoardDetection {
  bool found = false;
  std::string problem;                  // why not found
  std::vector<int> ids;                 // into target.Points()
  std::vector<Eigen::Vector2d> pixels;  // the points, sub-pixel (pixel centres at integers)
};

// The fewest points a detection keeps: a board pose needs four, non-collinear points;
// fewer than six on a ChArUco board or an aprilgrid is reported as not found.
inline constexpr int kMinBoardPoints = 6;

// `corner_window_px`: a chessboard's corners refined by cornerSubPix in a fixed half-window of
// that many pixels instead of half the smallest corner spacing (0, the default). A fixed
// window wider than half the spacing pulls a small board's corners onto their neighbours.
BoardDetection DetectBoard(const ColorImage& image, const BoardTarget& target,
                           int corner_window_px = 0);

// Whether this build can detect boards of that kind (aprilgrid needs libapriltag).
bool CanDetect(BoardTarget::Kind kind);

// OpenCV's own worker threads off for the process: its parallel chessboard detection
// (findChessboardCornersSB) and calibration reduce in an order that depends on the threads'
// timing, so the same views gave intrinsics differing in their last bits from run to run.
// lkcalib's stages run their poses in parallel themselves; `lkcalib` calls this at start.
void UseSerialOpenCv();

}  // namespace lkcalib
