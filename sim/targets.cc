#include "sim/targets.h"

#include <cmath>
#include <opencv2/aruco/charuco.hpp>

#include "lkcalib/vision/aprilgrid_detection.h"

namespace lkcalib::sim {
namespace {

// Colour of a chessboard of `columns` x `rows` squares whose lower-left corner is at
// (s0, t0); white outside. The lower-left square is black.
bool IsBlackSquare(double s, double t, double s0, double t0, int columns, int rows, double square) {
  const double i = std::floor((s - s0) / square);
  const double j = std::floor((t - t0) / square);
  if (i < 0 || j < 0 || i >= columns || j >= rows) return false;
  return (static_cast<long>(i) + static_cast<long>(j)) % 2 == 0;
}

}  // namespace

bool TargetConfig::Check(std::string* error) const {
  if (pattern != "chessboard" && pattern != "modified" && pattern != "charuco" &&
      pattern != "aprilgrid") {
    *error = "target.pattern: expected 'chessboard', 'modified', 'charuco' or 'aprilgrid', got '" +
             pattern + "'";
    return false;
  }
  if (pattern == "aprilgrid") {
    if (!AprilgridDetectionAvailable()) {
      *error =
          "target.pattern: aprilgrid needs libapriltag (Debian libapriltag-dev), absent at "
          "build time";
      return false;
    }
    if (AprilTagFamilyCodes(dictionary) == 0) {
      *error =
          "target.dictionary: expected an AprilTag family for an aprilgrid (tag36h11, "
          "tag25h9 or tag16h5), got '" +
          dictionary + "'";
      return false;
    }
    if (!(tag_spacing > 0.0 && tag_spacing < 2.0)) {
      *error = "target.tag_spacing: expected a gap between 0 and 2 tag sides";
      return false;
    }
    if (!(2 * square + tag_spacing * square <= std::min(width, height))) {
      *error = "target.square: expected at least 2 x 2 tags (with their spacing) on the board";
      return false;
    }
  }
  if (pattern == "charuco" && ArucoDictionaryIndex(dictionary) < 0) {
    *error =
        "target.dictionary: expected one of OpenCV's ArUco dictionaries, got '" + dictionary + "'";
    return false;
  }
  if (pattern == "charuco" && !(charuco_marker >= 0 && charuco_marker < square)) {
    *error = "target.charuco_marker: expected 0 (0.7 square) or a side smaller than the square";
    return false;
  }
  if (!(width > 0.1 && height > 0.1 && square > 0.005 && square < std::min(width, height))) {
    *error = "target: expected width, height > 0.1 m and 5 mm < square < the board";
    return false;
  }
  if (pattern == "modified" && !(band_height > 0 && band_centre - band_height / 2 > 0 &&
                                 band_centre + band_height / 2 < height)) {
    *error = "target.band_centre/band_height: expected the band inside the board";
    return false;
  }
  if (!(albedo_black >= 0 && albedo_black < albedo_white && albedo_white <= 1)) {
    *error = "target.albedo_black/albedo_white: expected 0 <= black < white <= 1";
    return false;
  }
  // Each tag or marker drawn needs a code of its own in the dictionary (checked last: the
  // board's layout and dictionary are valid by now).
  const std::string shortfall = DictionaryShortfall(BoardTargetOf(*this));
  if (!shortfall.empty()) {
    *error = "target.dictionary: " + shortfall;
    return false;
  }
  return true;
}

double BandBottom(const TargetConfig& config) {
  return config.pattern == "modified" ? config.band_centre - config.band_height / 2 : 0.0;
}

double BandTop(const TargetConfig& config) {
  return config.pattern == "modified" ? config.band_centre + config.band_height / 2 : config.height;
}

namespace {

// The squares of a board across and up, and the white margin each side (centred).
struct Grid {
  int columns = 0, rows = 0;
  double s0 = 0.0, t0 = 0.0;
};

Grid GridOf(const TargetConfig& config) {
  Grid grid;
  grid.columns = static_cast<int>(std::floor(config.width / config.square + 1e-9));
  grid.rows = static_cast<int>(std::floor(config.height / config.square + 1e-9));
  grid.s0 = 0.5 * (config.width - grid.columns * config.square);
  grid.t0 = 0.5 * (config.height - grid.rows * config.square);
  return grid;
}

// A ChArUco board drawn by OpenCV, `texels` a square, looked up at the nearest texel: row 0
// of the drawing is the board's top (t = t0 + rows square).
AlbedoFunction CharucoAlbedo(const TargetConfig& config, const Grid& grid) {
  const BoardTarget board = BoardTargetOf(config);
  const int texels = 64;
  const cv::Ptr<cv::aruco::CharucoBoard> charuco = cv::aruco::CharucoBoard::create(
      board.cols, board.rows, static_cast<float>(board.square), static_cast<float>(board.marker),
      cv::aruco::getPredefinedDictionary(static_cast<cv::aruco::PREDEFINED_DICTIONARY_NAME>(
          ArucoDictionaryIndex(board.dictionary))));
  cv::Mat drawing;
  charuco->draw(cv::Size(board.cols * texels, board.rows * texels), drawing, 0, 1);
  const double black = config.albedo_black, white = config.albedo_white;
  const double texel = config.square / texels;
  return [=](double s, double t) {
    const int c = static_cast<int>(std::floor((s - grid.s0) / texel));
    const int r = static_cast<int>(std::floor((grid.t0 + grid.rows * config.square - t) / texel));
    if (c < 0 || r < 0 || c >= drawing.cols || r >= drawing.rows) return white;
    return drawing.at<std::uint8_t>(r, c) < 128 ? black : white;
  };
}

// The aprilgrid drawn by DrawAprilgrid, centred on the board, at the nearest texel.
AlbedoFunction AprilgridAlbedo(const TargetConfig& config) {
  const BoardTarget board = BoardTargetOf(config);
  const int texels = 8;
  const GreyPicture drawing = DrawAprilgrid(board, texels);
  const double texel = drawing.cols > 0 ? board.tag / drawing.tag_texels : 1.0;
  const double s0 = 0.5 * (config.width - drawing.cols * texel);
  const double top = 0.5 * (config.height + drawing.rows * texel);
  const double black = config.albedo_black, white = config.albedo_white;
  return [=](double s, double t) {
    const int c = static_cast<int>(std::floor((s - s0) / texel));
    const int r = static_cast<int>(std::floor((top - t) / texel));
    if (c < 0 || r < 0 || c >= drawing.cols || r >= drawing.rows) return white;
    return drawing.at(r, c) < 128 ? black : white;
  };
}

}  // namespace

BoardTarget BoardTargetOf(const TargetConfig& config) {
  BoardTarget board;
  if (config.pattern == "aprilgrid") {
    const double pitch = (1.0 + config.tag_spacing) * config.square;
    board.kind = BoardTarget::Kind::kAprilgrid;
    board.tag = config.square;
    board.spacing = config.tag_spacing;
    board.cols = static_cast<int>(
        std::floor((config.width + config.tag_spacing * config.square) / pitch + 1e-9));
    board.rows = static_cast<int>(
        std::floor((config.height + config.tag_spacing * config.square) / pitch + 1e-9));
    board.dictionary = config.dictionary;
    return board;
  }
  const Grid grid = GridOf(config);
  board.square = config.square;
  if (config.pattern == "charuco") {
    board.kind = BoardTarget::Kind::kCharuco;
    board.rows = grid.rows, board.cols = grid.columns;
    board.marker = config.charuco_marker > 0 ? config.charuco_marker : 0.7 * config.square;
    board.dictionary = config.dictionary;
    return board;
  }
  board.cols = grid.columns - 1;
  board.rows = grid.rows - 1;
  if (config.pattern == "modified") {
    const int rows =
        static_cast<int>(std::floor((BandBottom(config) - grid.s0) / config.square + 1e-9));
    board.rows = rows - 1;
  }
  return board;
}

AlbedoFunction MakeTargetAlbedo(const TargetConfig& config) {
  const double black = config.albedo_black, white = config.albedo_white;
  const double square = config.square;
  const int columns = static_cast<int>(std::floor(config.width / square + 1e-9));
  const double s0 = 0.5 * (config.width - columns * square);  // centred, white margin
  if (config.pattern == "charuco") return CharucoAlbedo(config, GridOf(config));
  if (config.pattern == "aprilgrid") return AprilgridAlbedo(config);
  if (config.pattern == "chessboard") {
    const int rows = static_cast<int>(std::floor(config.height / square + 1e-9));
    const double t0 = 0.5 * (config.height - rows * square);
    return [=](double s, double t) {
      return IsBlackSquare(s, t, s0, t0, columns, rows, square) ? black : white;
    };
  }
  // Modified: chessboard below the band (from the same margin as the plain board), white
  // band, and a row of square markers centred in the part above the band.
  const double margin = s0;
  const double band_bottom = BandBottom(config), band_top = BandTop(config);
  const int rows = static_cast<int>(std::floor((band_bottom - margin) / square + 1e-9));
  const double t0 = band_bottom - rows * square;
  const double marker = config.marker_size;
  const double marker_t0 = 0.5 * (band_top + config.height) - 0.5 * marker;
  const int num_markers = 3;
  const double marker_gap = (config.width - num_markers * marker) / (num_markers + 1);
  return [=](double s, double t) {
    if (t < band_bottom) return IsBlackSquare(s, t, s0, t0, columns, rows, square) ? black : white;
    if (t <= band_top) return white;
    if (t >= marker_t0 && t < marker_t0 + marker) {
      for (int k = 0; k < num_markers; ++k) {
        const double m0 = marker_gap + k * (marker + marker_gap);
        if (s >= m0 && s < m0 + marker) return black;
      }
    }
    return white;
  };
}

}  // namespace lkcalib::sim
