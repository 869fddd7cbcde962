// 2-D laser scans stored as PCD files (PCD v0.7, pointclouds.org "The PCD (Point Cloud
// Data) file format"): the header entries VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH,
// HEIGHT, VIEWPOINT, POINTS and DATA, then the points as `ascii` lines, `binary` records
// (one point after the other) or `binary_compressed` (uint32 compressed and uncompressed
// sizes, then LZF of the fields one after the other).
//
// lkcalib reads PCD itself rather than through PCL io's PCDReader: the fuzzer found that
// PCDReader (Debian's PCL 1.13) dereferences null on an empty file and sizes a string
// from an uninitialised offset when the header is not what it expects, so it cannot be
// given a file before that file is known good, and knowing it good is reading it. A test
// checks this reader against PCL io on valid files (the real ACFR scans among them).
//
// Every header entry, count and size is checked against the format and against the
// bytes present; malformed input is an InputError "FILE: line N: FIELD: expected ...".
#pragma once

#include <array>
#include <string>
#include <vector>

namespace lkcalib {

// The returns of a 2-D scan: (x, y) of every point that is finite and not (0, 0, 0) (a
// missing return); a point with z != 0 is refused (not a 2-D scan).
std::vector<std::array<double, 2>> ReadPcdPoints(const std::string& path);
std::vector<std::array<double, 2>> ParsePcdPoints(const std::string& text, const std::string& path);

}  // namespace lkcalib
