// SCIP 2.0, the protocol of Hokuyo's URG, UTM and UST range finders (Hokuyo,
// "Communication Protocol Specification SCIP2.0"), without any I/O: framing, checksums,
// the 2- and 3-character encodings, and the replies of the commands lkcalib sends.
//
// Every exchange is a command line ending in LF; the reply is the command echoed, a
// status line (two characters and a checksum), any data lines, and an empty line. Every
// line but the echo ends in a checksum character: the sum of the line's bytes before it,
// its low 6 bits, plus 0x30 (for the `KEY:VALUE;` lines of VV, PP and II, the sum stops
// before the ';'). Ranges are encoded 6 bits a character (character - 0x30), two
// characters (GS, MS: up to 4095 mm) or three (GD, MD: up to 262143 mm), the data of a
// scan cut into lines of at most 64 characters, each followed by its checksum, a value
// possibly split across two lines. Values below 20 mm are error codes (no echo, too
// bright, ...), not ranges.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lkcalib {
namespace scip2 {

// The checksum character of `text` (the bytes before it on its line).
char Checksum(const std::string& text);

// Decodes `characters` (2 or 3 a value) into integers; empty with `error` set on a
// character outside 0x30-0x6f or a length that is not a multiple of the width.
std::optional<std::vector<std::uint32_t>> Decode(const std::string& data, int width,
                                                 std::string* error);

// One reply block: the lines up to (not including) the empty line, split at LF.
struct Reply {
  std::string echo;                // the command as the device echoed it
  std::string status;              // two characters, "00" (done) or "99" (scan data), ...
  std::vector<std::string> lines;  // the lines after the status, checksums still on
};

// Checks every checksum of a reply after the echo; false with `error` naming the line.
bool CheckReply(const Reply& reply, bool key_value_lines, std::string* error);

// `KEY:VALUE;c` lines (VV, PP, II) into a map; false with `error` on a malformed line.
bool ParseKeyValues(const Reply& reply, std::map<std::string, std::string>* values,
                    std::string* error);

// The scan geometry the device states in PP (never assumed).
struct SensorParameters {
  std::string model;  // MODL
  int dmin_mm = 0, dmax_mm = 0;
  int ares = 0, amin = 0, amax = 0, afrt = 0;
  int scan_rpm = 0;
  // The angle of step `step` (rad): (step - AFRT) 2 pi / ARES.
  double StepAngle(int step) const;
};
// From a PP reply's key-value lines; false with `error` naming the missing or bad key.
bool ParseParameters(const std::map<std::string, std::string>& values, SensorParameters* out,
                     std::string* error);

// A scan reply of GD/GS/MD/MS: the timestamp (ms, 24 bits) and per step its raw value (mm,
// or an error code below 20).
struct ScanData {
  std::uint32_t timestamp_ms = 0;
  std::vector<std::uint32_t> values;
};
// Decodes the data lines (timestamp first) with `width` characters a value; false with
// `error` on a checksum or a length that does not match `expected_values`.
bool ParseScan(const Reply& reply, int width, int expected_values, ScanData* scan,
               std::string* error);

// "GD0044072501" and the like: start and end step, cluster count.
std::string SingleScanCommand(bool three_characters, int start, int end, int cluster);
// "MD0044072501000": start, end, cluster, scan interval (0-9), number of scans (0 = endless).
std::string StreamCommand(bool three_characters, int start, int end, int cluster, int interval,
                          int scans);

// Splits a byte stream into reply blocks (lines up to an empty line). Bytes that cannot be
// the start of a reply (not printable, a lone LF) are skipped; a partial block stays
// buffered until more bytes arrive.
class ReplyReader {
 public:
  void Append(const std::string& bytes);
  // The next complete reply, if any.
  std::optional<Reply> Next();
  // The next complete reply whose echo starts with `echo_prefix`: bytes before the first
  // line that starts with it are dropped (garbage glued to a reply, other replies).
  std::optional<Reply> NextFor(const std::string& echo_prefix);
  void Clear() { buffer_.clear(); }
  size_t Buffered() const { return buffer_.size(); }

 private:
  std::string buffer_;
};

}  // namespace scip2
}  // namespace lkcalib
