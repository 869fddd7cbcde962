// Calibration boards, `lkcalib-target/1` (docs/design.md, "File formats"):
//   format: lkcalib-target/1
//   kind: chessboard | charuco | aprilgrid
//   rows, cols   a chessboard's inner corners (OpenCV's pattern size is cols x rows);
//                a ChArUco board's squares; an aprilgrid's tags (Kalibr's tagRows, tagCols)
//   square       m, the side of a chessboard or ChArUco square
//   marker       m, ChArUco: the side of its ArUco markers (< square)
//   tag          m, aprilgrid: the side of a tag (Kalibr's tagSize)
//   spacing      aprilgrid: the gap between tags over the tag's side (Kalibr's tagSpacing)
//   dictionary   ChArUco: OpenCV's name (DICT_4X4_50 ... DICT_APRILTAG_36h11);
//                aprilgrid: the AprilTag family (tag36h11, tag25h9, tag16h5)
// and the points each board gives a detector, in the board's frame: x along the columns,
// y along the rows, z = 0 the board's plane, the origin at the first point's corner.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace lkcalib {

struct BoardTarget {
  enum class Kind { kChessboard, kCharuco, kAprilgrid };
  Kind kind = Kind::kChessboard;
  int rows = 0, cols = 0;
  double square = 0.0;              // chessboard, charuco
  double marker = 0.0;              // charuco
  double tag = 0.0, spacing = 0.0;  // aprilgrid
  std::string dictionary;           // charuco, aprilgrid

  // The detectable points, metres, with these ids (index in the list):
  //   chessboard  the rows x cols inner corners row by row (findChessboardCorners' order);
  //   charuco     the (rows - 1) x (cols - 1) inner chessboard corners row by row, at
  //               (c + 1, r + 1) squares from the board's corner;
  //   aprilgrid   four corners a tag, tag k = r cols + c, corner ids 4 k + {0, 1, 2, 3}:
  //               (0, 0), (tag, 0), (tag, tag), (0, tag) from the tag's corner, tags
  //               (1 + spacing) tag apart.
  // A detector's own ids (OpenCV's ChArUco corners, AprilTag ids) are mapped onto these
  // where the detector is wrapped, checked against the library's board.
  std::vector<Eigen::Vector3d> Points() const;
};

const char* ToString(BoardTarget::Kind kind);  // "chessboard", "charuco", "aprilgrid"

// The position of an ArUco dictionary's name in OpenCV's cv::aruco::PREDEFINED_DICTIONARY_NAME
// (DICT_4X4_50 = 0 ... DICT_APRILTAG_36h11 = 20); -1 for a name that is not one.
int ArucoDictionaryIndex(const std::string& name);

// The number of tags of a libapriltag family (tag36h11, tag25h9, tag16h5); 0 for a name that
// is not one.
int AprilTagFamilyCodes(const std::string& name);

// Empty when the board's dictionary has a code for each of its markers (a ChArUco board's
// white squares, an aprilgrid's tags; a chessboard has none), else what is short, e.g.
// "tag16h5 has 30 tags, the grid needs 36". The dictionary's name must be a known one.
std::string DictionaryShortfall(const BoardTarget& board);

// InputError "FILE: FIELD: expected ..., got ..." on a bad file.
BoardTarget ReadTarget(const std::string& path);
BoardTarget ParseTarget(const std::string& text, const std::string& source);
std::string FormatTarget(const BoardTarget& target);

}  // namespace lkcalib
