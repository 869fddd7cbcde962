// Board descriptions, lkcalib-target/1: each kind's points where its detector puts them,
// and the one-line errors.
#include "lkcalib/io/target.h"

#include <gtest/gtest.h>

#include "testing/errors.h"

namespace lkcalib {
namespace {

using testing::InputErrorOf;

// The paper's board: 80 x 80 cm, 89 mm squares, so 8 x 8 inner corners.
TEST(Target, AChessboardsPointsAreItsInnerCornersRowByRow) {
  const BoardTarget board = ParseTarget(
      "format: lkcalib-target/1\nkind: chessboard\nrows: 8\ncols: 8\nsquare: 0.089\n", "b.yaml");
  const std::vector<Eigen::Vector3d> points = board.Points();
  ASSERT_EQ(points.size(), 64u);
  EXPECT_EQ(points[0], Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(points[1].x(), 0.089);  // along the row first
  EXPECT_DOUBLE_EQ(points[8].y(), 0.089);
  EXPECT_DOUBLE_EQ(points[63].x(), 7 * 0.089);
  EXPECT_EQ(ParseTarget(FormatTarget(board), "again").Points(), points);
}

TEST(Target, AChArUcoBoardsPointsAreItsInnerSquareCorners) {
  const BoardTarget board = ParseTarget(
      "format: lkcalib-target/1\nkind: charuco\nrows: 5\ncols: 7\nsquare: 0.04\nmarker: 0.03\n"
      "dictionary: DICT_4X4_50\n",
      "b.yaml");
  const std::vector<Eigen::Vector3d> points = board.Points();
  ASSERT_EQ(points.size(), 4u * 6u);  // (rows - 1) x (cols - 1) inner corners
  EXPECT_DOUBLE_EQ(points[0].x(), 0.04);
  EXPECT_DOUBLE_EQ(points[0].y(), 0.04);
  EXPECT_DOUBLE_EQ(points[6].y(), 0.08);  // id 6 starts the second row
  const BoardTarget again = ParseTarget(FormatTarget(board), "again");
  EXPECT_EQ(again.dictionary, "DICT_4X4_50");
  EXPECT_EQ(again.marker, board.marker);
}

// Kalibr's aprilgrid: 6 x 6 tags of 88 mm, spacing 0.3 of a tag.
TEST(Target, AnAprilgridsPointsAreFourCornersATag) {
  const BoardTarget board = ParseTarget(
      "format: lkcalib-target/1\nkind: aprilgrid\nrows: 6\ncols: 6\ntag: 0.088\nspacing: 0.3\n",
      "b.yaml");
  EXPECT_EQ(board.dictionary, "tag36h11");
  const std::vector<Eigen::Vector3d> points = board.Points();
  ASSERT_EQ(points.size(), 4u * 36u);
  EXPECT_DOUBLE_EQ(points[2].x(), 0.088);  // tag 0's third corner: (tag, tag)
  EXPECT_DOUBLE_EQ(points[2].y(), 0.088);
  EXPECT_NEAR(points[4].x(), 1.3 * 0.088, 1e-15);      // tag 1 starts one pitch along
  EXPECT_NEAR(points[4 * 6].y(), 1.3 * 0.088, 1e-15);  // tag 6 one pitch up
}

TEST(Target, BadBoardsAreRefusedNamingTheField) {
  const std::string head = "format: lkcalib-target/1\n";
  const struct {
    std::string text, expected;
  } cases[] = {
      {head + "kind: checkerboard\nrows: 8\ncols: 8\nsquare: 0.089\n",
       "kind: expected chessboard, charuco or aprilgrid"},
      {head + "kind: chessboard\nrows: 8\ncols: 8\n", "square: missing key (a chessboard needs"},
      {head + "kind: chessboard\nrows: 2\ncols: 8\nsquare: 0.089\n", "rows: expected 3..1000"},
      {head + "kind: chessboard\nrows: 8\ncols: 8\nsquare: 0.089\nmarker: 0.05\n",
       "marker: not a key of a chessboard"},
      {head + "kind: chessboard\nrows: 8\ncols: 8\nsquare: 0.089\nsqare: 1\n",
       "sqare: unknown key"},
      {head +
           "kind: charuco\nrows: 5\ncols: 7\nsquare: 0.04\nmarker: 0.05\ndictionary: DICT_4X4_50\n",
       "marker: expected a marker smaller than its square"},
      {head + "kind: charuco\nrows: 5\ncols: 7\nsquare: 0.04\nmarker: 0.03\ndictionary: DICT_4x4\n",
       "dictionary: expected one of DICT_4X4_50"},
      {head + "kind: charuco\nrows: 12\ncols: 12\nsquare: 0.04\nmarker: 0.03\n"
              "dictionary: DICT_4X4_50\n",
       "dictionary: DICT_4X4_50 has 50 markers, the board needs 72"},
      {head + "kind: aprilgrid\nrows: 8\ncols: 8\ntag: 0.05\nspacing: 0.3\ndictionary: tag16h5\n",
       "dictionary: tag16h5 has 30 tags, the grid needs 64"},
      {"format: lkcalib-target/2\nkind: chessboard\n", "format: expected 'lkcalib-target/1'"},
  };
  for (const auto& c : cases) {
    const std::string error = InputErrorOf([&] { ParseTarget(c.text, "board.yaml"); });
    EXPECT_NE(error.find("board.yaml: " + c.expected), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace lkcalib
