// Calibration targets of the paper (its Figure 3) as albedo functions over the board's
// own coordinates (s from the left edge, t from the bottom edge, metres, as seen from the
// front): `chessboard`, 89 mm squares; `modified`, a white band across the board where
// the laser plane crosses it, visual markers above it, the chessboard kept below;
// `charuco`, a ChArUco board of OpenCV's layout (the aruco module's CharucoBoard drawing,
// the square at its top-left black) for the colour camera; `aprilgrid`, AprilTags in
// Kalibr's aprilgrid layout (libapriltag's tag images). Each board says what a
// detector looks for in it as an lkcalib-target/1 (BoardTargetOf).
#pragma once

#include <string>

#include "lkcalib/io/target.h"
#include "sim/scene.h"

namespace lkcalib::sim {

struct TargetConfig {
  std::string pattern = "chessboard";  // or "modified", "charuco", "aprilgrid"
  double width = 0.80;                 // paper: 80 x 80 cm
  double height = 0.80;
  double square = 0.089;        // paper: 89 x 89 mm squares
  double band_centre = 0.40;    // modified: band centre above the bottom edge, m
  double band_height = 0.16;    // modified: band height, m
  double marker_size = 0.089;   // modified: side of the square markers above the band
  double charuco_marker = 0.0;  // charuco: ArUco marker side, m (0: 0.7 square)
  // charuco: an OpenCV dictionary; aprilgrid: an AprilTag family (tag36h11, tag25h9, tag16h5).
  std::string dictionary = "DICT_4X4_50";
  double tag_spacing = 0.3;    // aprilgrid: the gap between tags, in tag sides (Kalibr's)
  double albedo_black = 0.05;  // near-infrared albedo of the black print
  double albedo_white = 0.90;  // and of the white paper
  bool Check(std::string* error) const;
};

AlbedoFunction MakeTargetAlbedo(const TargetConfig& config);

// The board a colour camera's detector looks for: the chessboard's inner corners (a
// modified target's: of its chessboard below the band), the ChArUco board, or the
// aprilgrid (its tags `square` wide, as many as fit, centred).
BoardTarget BoardTargetOf(const TargetConfig& config);

// Band limits (t from the bottom edge) of a modified target; of the whole board otherwise.
double BandBottom(const TargetConfig& config);
double BandTop(const TargetConfig& config);

}  // namespace lkcalib::sim
