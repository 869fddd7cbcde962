// The per-pose files of a dataset (datasets/README.md): laser scan CSVs, 16-bit depth and
// 8-bit mask PNGs. Every problem is an InputError naming the file, the line or the field.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lkcalib/sensor/depth_image.h"
#include "lkcalib/sensor/laser_scan.h"

namespace lkcalib {

// One laser scan file: header line, then index,angle,range,intensity per beam (range
// empty when invalid).
LaserScanRecord ReadLaserCsv(const std::string& path, const LaserGeometry& geometry);
std::string FormatLaserCsv(const LaserScanRecord& scan);
// index,angle,range only (range empty when none): the true obstacle ranges of a
// simulated pose. ReadLaserCsv reads it back (intensities then all empty).
std::string FormatRangesCsv(const LaserScanRecord& scan);

// Every scan of a pose (a laser stream's raw file, datasets/README.md): header
// `time,0,1,...,N-1`, then one row a scan: its time (s from the recording's start) and
// each beam's range (m, empty when invalid).
LaserScanSeries ReadLaserScansCsv(const std::string& path, const LaserGeometry& geometry);
std::string FormatLaserScansCsv(const LaserScanSeries& series);

// 16-bit depth PNG (0 = invalid); throws InputError on a bad file.
DepthImage ReadDepthPng(const std::string& path, const DepthIntrinsics& intrinsics);
void WritePng16(const std::string& path, int width, int height,
                const std::vector<std::uint16_t>& values);
void WritePng8(const std::string& path, int width, int height,
               const std::vector<std::uint8_t>& values);
std::vector<std::uint8_t> ReadPng8(const std::string& path, int width, int height);

}  // namespace lkcalib
