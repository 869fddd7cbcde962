// A folder in the layout of Herrera, Kannala & Heikkilä's Kinect calibration toolbox (its
// sample data and what its capture tool writes) into a dataset:
//   NNNN-d.pgm   the raw disparity as libfreenect returns it: a binary PGM (netpbm's P5,
//                maxval 2047 or 2048, two bytes a sample, most significant first), 640 x 480,
//                11-bit values, 2047 no reading;
//   NNNN-c1.jpg  the Kinect's colour camera at the same instant (any size, the same for
//                every frame: 1280 x 1024 or 640 x 480).
// A pose is a number NNNN with either file or both (ids are those numbers). The depth stream
// keeps each raw frame as its raw file and the depth converted through the depth unit
// (sensor/depth_unit.h; `--depth-unit`, else the nominal Kinect constants, said in a note),
// which is written into the dataset as depth_unit.yaml. The toolbox's hand-drawn polygons
// (a YAML map `NNNN-d.pgm: [[u, v], ...]`) become the poses' ROIs when given. No laser.
#pragma once

#include <optional>
#include <string>

#include "lkcalib/import/imported_dataset.h"
#include "lkcalib/sensor/depth_unit.h"

namespace lkcalib {

struct KinectToolboxImportOptions {
  std::string folder;
  std::optional<DepthUnit> depth_unit;            // none: NominalKinectUnit()
  std::string depth_unit_file;                    // where it came from, for the manifest's source
  std::string polygons;                           // optional: toolbox_depth_polygons.yaml
  std::optional<PinholeCamera> color_intrinsics;  // none: the colour stream has none
};

struct KinectToolboxImport {
  Dataset dataset;
  std::vector<ImportedPose> poses;
  std::string note;  // what was assumed
};

// Decodes and checks every file, then writes `out` (new or empty; nothing is written when
// any input is bad).
KinectToolboxImport ImportKinectToolbox(const KinectToolboxImportOptions& options,
                                        const std::string& out);

// One raw disparity PGM from bytes (`source` names them in errors): P5, 640 x 480, maxval
// 2047 or 2048, values at most 2047. The fuzz target's entry.
DepthImage DecodeKinectRawPgm(const std::string& bytes, const std::string& source);

// libfreenect's and ROS's constants for a Kinect v1 without its own calibration: fx = fy =
// 575.8157, (314.5, 235.5), b = 0.075 m, raw offset 1090 (z = 8 fx b / (1090 - d)).
DepthUnit NominalKinectUnit();

}  // namespace lkcalib
