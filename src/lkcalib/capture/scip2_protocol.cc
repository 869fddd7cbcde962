#include "lkcalib/capture/scip2_protocol.h"

#include <cstdio>
#include <sstream>

namespace lkcalib {
namespace scip2 {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool ParseInt(const std::string& text, int* value) {
  if (text.empty() || text.size() > 9) return false;
  int v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + (c - '0');
  }
  *value = v;
  return true;
}

}  // namespace

char Checksum(const std::string& text) {
  unsigned sum = 0;
  for (unsigned char c : text) sum += c;
  return static_cast<char>((sum & 0x3f) + 0x30);
}

std::optional<std::vector<std::uint32_t>> Decode(const std::string& data, int width,
                                                 std::string* error) {
  if (width < 2 || width > 4 || data.size() % width != 0) {
    *error = "expected a multiple of " + std::to_string(width) + " characters, got " +
             std::to_string(data.size());
    return std::nullopt;
  }
  std::vector<std::uint32_t> values;
  values.reserve(data.size() / width);
  for (size_t i = 0; i < data.size(); i += width) {
    std::uint32_t value = 0;
    for (int k = 0; k < width; ++k) {
      const unsigned char c = static_cast<unsigned char>(data[i + k]);
      if (c < 0x30 || c > 0x6f) {
        char hex[8];
        std::snprintf(hex, sizeof(hex), "0x%02x", c);
        *error = std::string("character ") + hex + " at " + std::to_string(i + k) +
                 " is outside the encoding (0x30-0x6f)";
        return std::nullopt;
      }
      value = (value << 6) | (c - 0x30);
    }
    values.push_back(value);
  }
  return values;
}

bool CheckReply(const Reply& reply, bool key_value_lines, std::string* error) {
  if (reply.status.size() != 3 || Checksum(reply.status.substr(0, 2)) != reply.status[2]) {
    *error = "status line '" + reply.status + "': bad checksum or length";
    return false;
  }
  for (size_t i = 0; i < reply.lines.size(); ++i) {
    const std::string& line = reply.lines[i];
    if (line.size() < 2) {
      *error = "line " + std::to_string(i + 3) + " of the reply: too short for a checksum";
      return false;
    }
    std::string body = line.substr(0, line.size() - 1);
    if (key_value_lines && !body.empty() && body.back() == ';') body.pop_back();
    if (Checksum(body) != line.back()) {
      *error = "line " + std::to_string(i + 3) + " of the reply: checksum '" +
               std::string(1, line.back()) + "', expected '" + Checksum(body) + "'";
      return false;
    }
  }
  return true;
}

bool ParseKeyValues(const Reply& reply, std::map<std::string, std::string>* values,
                    std::string* error) {
  for (const std::string& line : reply.lines) {
    const size_t colon = line.find(':');
    const size_t semicolon = line.rfind(';');
    if (colon == std::string::npos || semicolon == std::string::npos || semicolon < colon ||
        semicolon + 2 != line.size()) {
      *error = "expected KEY:VALUE;c, got '" + line + "'";
      return false;
    }
    (*values)[line.substr(0, colon)] = line.substr(colon + 1, semicolon - colon - 1);
  }
  return true;
}

double SensorParameters::StepAngle(int step) const { return (step - afrt) * 2.0 * kPi / ares; }

bool ParseParameters(const std::map<std::string, std::string>& values, SensorParameters* out,
                     std::string* error) {
  auto number = [&](const char* key, int* value, bool required) {
    const auto it = values.find(key);
    if (it == values.end()) {
      if (required) *error = std::string("PP: ") + key + ": missing";
      return !required;
    }
    // SCAN may read "600" or "600rpm" depending on the model: leading digits.
    std::string digits;
    for (char c : it->second) {
      if (c < '0' || c > '9') break;
      digits += c;
    }
    if (!ParseInt(digits, value)) {
      *error = std::string("PP: ") + key + ": expected a number, got '" + it->second + "'";
      return false;
    }
    return true;
  };
  SensorParameters p;
  const auto model = values.find("MODL");
  if (model != values.end()) p.model = model->second;
  if (!number("DMIN", &p.dmin_mm, true) || !number("DMAX", &p.dmax_mm, true) ||
      !number("ARES", &p.ares, true) || !number("AMIN", &p.amin, true) ||
      !number("AMAX", &p.amax, true) || !number("AFRT", &p.afrt, true) ||
      !number("SCAN", &p.scan_rpm, false)) {
    return false;
  }
  if (p.ares <= 0 || p.amin > p.amax || p.afrt < p.amin || p.afrt > p.amax ||
      p.dmin_mm >= p.dmax_mm) {
    *error = "PP: expected ARES > 0, AMIN <= AFRT <= AMAX and DMIN < DMAX";
    return false;
  }
  *out = p;
  return true;
}

bool ParseScan(const Reply& reply, int width, int expected_values, ScanData* scan,
               std::string* error) {
  if (!CheckReply(reply, false, error)) return false;
  if (reply.lines.empty()) {
    *error = "scan reply without a timestamp line";
    return false;
  }
  const std::string& stamp_line = reply.lines.front();
  if (stamp_line.size() != 5) {
    *error = "timestamp line '" + stamp_line + "': expected 4 characters and a checksum";
    return false;
  }
  const auto stamp = Decode(stamp_line.substr(0, 4), 4, error);
  if (!stamp) return false;
  std::string data;
  for (size_t i = 1; i < reply.lines.size(); ++i) {
    const std::string& line = reply.lines[i];
    if (line.size() > 65) {
      *error = "data line " + std::to_string(i + 3) + ": longer than 64 characters";
      return false;
    }
    data += line.substr(0, line.size() - 1);
  }
  const auto values = Decode(data, width, error);
  if (!values) return false;
  if (static_cast<int>(values->size()) != expected_values) {
    *error = "expected " + std::to_string(expected_values) + " values, got " +
             std::to_string(values->size()) + " (a truncated or foreign scan)";
    return false;
  }
  scan->timestamp_ms = (*stamp)[0];
  scan->values = *values;
  return true;
}

std::string SingleScanCommand(bool three_characters, int start, int end, int cluster) {
  char text[32];
  std::snprintf(text, sizeof(text), "%s%04d%04d%02d", three_characters ? "GD" : "GS", start, end,
                cluster);
  return text;
}

std::string StreamCommand(bool three_characters, int start, int end, int cluster, int interval,
                          int scans) {
  char text[32];
  std::snprintf(text, sizeof(text), "%s%04d%04d%02d%01d%02d", three_characters ? "MD" : "MS", start,
                end, cluster, interval, scans);
  return text;
}

void ReplyReader::Append(const std::string& bytes) { buffer_ += bytes; }

std::optional<Reply> ReplyReader::NextFor(const std::string& echo_prefix) {
  const std::string& marker = echo_prefix;
  size_t at = buffer_.find(marker);
  if (at == std::string::npos) {
    // Keep only what could still begin the echo.
    if (buffer_.size() > marker.size()) buffer_.erase(0, buffer_.size() - marker.size());
    return std::nullopt;
  }
  buffer_.erase(0, at);
  while (std::optional<Reply> reply = Next()) {
    if (reply->echo.rfind(echo_prefix, 0) == 0) return reply;
    at = buffer_.find(marker);
    if (at == std::string::npos) return std::nullopt;
    buffer_.erase(0, at);
  }
  return std::nullopt;
}

std::optional<Reply> ReplyReader::Next() {
  while (true) {
    // Resynchronise: a reply starts at a printable byte after any stray LFs and garbage.
    size_t start = 0;
    while (start < buffer_.size() && (buffer_[start] == '\n' || buffer_[start] == '\r' ||
                                      static_cast<unsigned char>(buffer_[start]) < 0x20 ||
                                      static_cast<unsigned char>(buffer_[start]) > 0x7e)) {
      ++start;
    }
    buffer_.erase(0, start);
    const size_t end = buffer_.find("\n\n");
    if (end == std::string::npos) return std::nullopt;
    std::vector<std::string> lines;
    std::stringstream block(buffer_.substr(0, end));
    buffer_.erase(0, end + 2);
    std::string line;
    bool printable = true;
    while (std::getline(block, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      for (unsigned char c : line) printable = printable && c >= 0x20 && c <= 0x7e;
      lines.push_back(line);
    }
    // A block of garbage (unprintable bytes, or no status line) is dropped, not returned.
    if (!printable || lines.size() < 2) continue;
    Reply reply;
    reply.echo = lines[0];
    reply.status = lines[1];
    reply.lines.assign(lines.begin() + 2, lines.end());
    return reply;
  }
}

}  // namespace scip2
}  // namespace lkcalib
