// A depth camera's own calibration as a file (sensor/depth_unit.h; datasets/README.md, "The
// depth unit"), in two forms:
//  - lkcalib's `lkcalib-depth-unit/1` YAML, its disparity distortion map (when it has one) in
//    a Portable Float Map beside it (PFM: "Pf" or "PF" header, width and height, a scale
//    whose sign is the byte order, then float32 rows from the bottom row up; Paul Debevec's
//    format as netpbm documents it), NaN where the map is unknown;
//  - the OpenCV FileStorage YAML that Herrera et al.'s Kinect calibration toolbox writes
//    (save_calib_yml.m): dK, dkc, dc, dc_alpha, dc_beta, and where present the colour camera
//    rK1, rkc1, rsize1, the link dR, dt (X_rgb = dR X_depth + dt, m) and the stated
//    uncertainties err_* (3 sigma); a file of dc, dc_alpha and dc_beta alone (the toolbox's
//    distortion-only results) takes the nominal Kinect pinhole. Other keys are the toolbox's
//    own (rK2, color_error_var, depth_error_var) and are not read. Matrices are `!!opencv-matrix`
//    {rows, cols, dt, data}; what OpenCV's reader accepts there (a first line `%YAML:1.0` or
//    `%YAML 1.0`, dt f or d) this reader does. A map value of exactly 1.0 is a pixel the toolbox
//    never fitted (its initial value): unknown.
// Every problem is an InputError naming the file and the field.
#pragma once

#include <optional>
#include <string>

#include "lkcalib/geometry/rigid_transform.h"
#include "lkcalib/io/correspondences.h"
#include "lkcalib/sensor/depth_unit.h"

namespace lkcalib {

inline constexpr char kDepthUnitFormat[] = "lkcalib-depth-unit/1";

// What the toolbox's file holds beyond the depth unit.
struct KinectToolboxCalibration {
  DepthUnit depth;
  std::optional<PinholeCamera> color;               // rK1, rkc1 at rsize1
  std::optional<RigidTransform> camera_from_depth;  // dR, dt
  // 1-sigma of the link (err_dR as rotation-vector components, rad; err_dt, m), / 3.
  std::optional<std::array<double, 3>> rotation_sigma, translation_sigma;
  int unknown_map_pixels = 0;      // the map's values of exactly 1.0
  bool intrinsics_in_file = true;  // false: no dK (a distortion-only result), nominal pinhole
};

// Either form, told apart by its content (`format: lkcalib-depth-unit/1`, or an OpenCV
// YAML with dK). `--depth-unit FILE` everywhere.
DepthUnit ReadDepthUnit(const std::string& path);
DepthUnit ParseDepthUnit(const std::string& text, const std::string& source);
// The unit at `unit_path`, checked to be the one a correspondence file's depth was made with
// (its depth_camera's fx, when the file has the block): what `rig` and `calibrate` correct.
// InputError naming `planes_path` when it is another.
DepthUnit ReadDepthUnitOfPlanes(const std::string& unit_path, const CorrespondenceSet& planes,
                                const std::string& planes_path);

// The toolbox's file when `path` is an OpenCV YAML (its `%YAML` directive), else nothing:
// for a reader that takes either the toolbox's file or one of its own (a given link, a
// camera's intrinsics).
std::optional<KinectToolboxCalibration> ReadIfKinectToolboxYaml(const std::string& path);

// The toolbox's file alone.
KinectToolboxCalibration ReadKinectToolboxYaml(const std::string& path);
KinectToolboxCalibration ParseKinectToolboxYaml(const std::string& text, const std::string& source);

// Writes `path` (atomically) and, when the unit has a map, `path` with .yaml replaced by
// .pfm beside it (the YAML names it). InputError naming the path on failure.
void WriteDepthUnit(const std::string& path, const DepthUnit& unit);
std::string FormatDepthUnit(const DepthUnit& unit, const std::string& map_file);

// The PFM map alone (read: `width` x `height` expected).
std::vector<float> ReadPfm(const std::string& path, int width, int height);
std::vector<float> ParsePfm(const std::string& bytes, const std::string& source, int width,
                            int height);
std::string FormatPfm(const std::vector<float>& values, int width, int height);

}  // namespace lkcalib
