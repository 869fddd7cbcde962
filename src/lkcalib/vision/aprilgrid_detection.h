// AprilTag grids in Kalibr's layout (Kalibr's wiki, "Calibration targets": tagRows x tagCols
// tags of side tagSize, tagSpacing x tagSize apart; tag k at column k % cols, row k / cols
// from the board's first corner) through libapriltag 3 (apriltag.h): the family the
// target names (tag36h11, tag25h9, tag16h5), at most 2 corrected bits, tags whose id is
// not on the board dropped. A tag's corners come as libapriltag gives them,
// counter-clockwise from the corner at tag coordinates (-1, 1), which is
// BoardTarget::Points()'s corner order (0, 0), (tag, 0), (tag, tag), (0, tag). Also the
// grid's picture, for the simulator and the tests.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "lkcalib/io/target.h"

namespace lkcalib {

struct AprilgridCorner {
  int id = 0;  // 4 tag + corner, BoardTarget::Points()'s id
  Eigen::Vector2d pixel;
};

// Whether libapriltag was found at configure time.
bool AprilgridDetectionAvailable();

// Corners of the board's tags in an 8-bit grey image, sorted by id; false with `problem`
// when fewer than kMinBoardPoints / 4 + 1 tags are found or the family is unknown.
bool DetectAprilgrid(const std::vector<std::uint8_t>& grey, int width, int height,
                     const BoardTarget& target, std::vector<AprilgridCorner>* corners,
                     std::string* problem);

// A grey picture, row-major, white 255 and black 0.
struct GreyPicture {
  int rows = 0, cols = 0;
  int tag_texels = 0;  // an aprilgrid's: the side of a tag's black square, in texels
  std::vector<std::uint8_t> pixels;
  std::uint8_t at(int r, int c) const { return pixels[static_cast<size_t>(r) * cols + c]; }
};

// The board's tags in that layout, `texels` a tag bit: tag k at column k % cols and row
// k / cols counted from the bottom, the black squares (the tags inside their white border)
// target.tag wide and target.spacing x tag apart; row 0 of the picture is the board's top.
// The tags only: not Kalibr's small squares between them, which libapriltag does not
// need. Empty without libapriltag or for an unknown family.
GreyPicture DrawAprilgrid(const BoardTarget& target, int texels);

}  // namespace lkcalib
