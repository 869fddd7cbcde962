// Writing an imported capture as a `lkcalib-dataset/1` folder (datasets/README.md): every
// importer (bags, MCAP, TUM, PCD, laser CSV) decodes and checks all of its input first,
// then hands the poses here, so that bad input never leaves a half-written dataset.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lkcalib/io/dataset.h"
#include "lkcalib/io/dataset_files.h"
#include "lkcalib/sensor/color_image.h"
#include "lkcalib/sensor/depth_image.h"
#include "lkcalib/sensor/depth_unit.h"
#include "lkcalib/sensor/laser_scan.h"

namespace lkcalib {

struct ImportedPose {
  std::optional<DepthImage> depth;       // millimetres, the dataset's depth_scale 0.001
  std::optional<DepthImage> raw_depth;   // the raw 11-bit disparity it was converted from
  std::optional<RegionOfInterest> roi;   // a selection of the target the source came with
  std::optional<ColorImage> color;       // the colour stream's frame, 8-bit RGB
  std::optional<LaserScanRecord> laser;  // the dataset's laser geometry
  int id = -1;                           // the pose's id; -1: its index
  double time = 0.0;                     // s from the recording's start, for the summary
  int scans = 0;                         // laser scans merged into `laser` (per-beam median)
  // Those scans and their times, written as the laser stream's raw file when not empty.
  LaserScanSeries all_scans;
};

// Refuses (InputError) an `out` folder that exists and is not empty, and a pose with
// no device; writes depth/NNN.png (and depth/NNN_raw.png), color/NNN.png, laser/NNN.csv (and
// laser/NNN_scans.csv, every scan, when the pose keeps them) and the manifest last. `header` gives
// source and the streams; its poses are ignored. With `depth_unit`, the depth stream's unit is
// written as depth_unit.yaml (and its map depth_unit.pfm) before the manifest, which names it.
Dataset WriteImportedDataset(const std::string& out, Dataset header,
                             const std::vector<ImportedPose>& poses,
                             const DepthUnit* depth_unit = nullptr);

// The folder must be new or empty: checked before an importer reads anything.
void RequireEmptyOutput(const std::string& out);

}  // namespace lkcalib
