#include "lkcalib/import/pcd_scan.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/io/read_file.h"

namespace lkcalib {

namespace {

std::optional<double> Number(const std::string& text) {
  if (text == "nan" || text == "-nan" || text == "NaN") return NAN;
  if (text == "inf") return INFINITY;
  if (text == "-inf") return -INFINITY;
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size()) return std::nullopt;
  return value;
}

struct Field {
  std::string name;
  int size = 4;
  char type = 'F';
  long count = 1;
  long byte_offset = 0;   // in a binary record
  long value_offset = 0;  // in an ascii line
};

// LZF (liblzf's format, as PCL writes binary_compressed): a control byte below 32 copies
// that many + 1 literal bytes; otherwise its top 3 bits (7: plus the next byte) + 2 bytes
// are copied from back (low 5 bits << 8 | next byte) + 1 bytes earlier in the output.
bool LzfDecompress(const std::uint8_t* in, size_t in_size, std::uint8_t* out, size_t out_size) {
  size_t i = 0, o = 0;
  while (i < in_size) {
    const unsigned control = in[i++];
    if (control < 32) {
      const size_t length = control + 1;
      if (length > in_size - i || length > out_size - o) return false;
      std::memcpy(out + o, in + i, length);
      i += length;
      o += length;
      continue;
    }
    size_t length = control >> 5;
    if (length == 7) {
      if (i >= in_size) return false;
      length += in[i++];
    }
    length += 2;
    if (i >= in_size) return false;
    const size_t back = ((control & 0x1f) << 8 | in[i++]) + 1;
    if (back > o || length > out_size - o) return false;
    for (size_t k = 0; k < length; ++k, ++o) out[o] = out[o - back];  // may overlap
  }
  return o == out_size;
}

double Value(const std::uint8_t* p, const Field& field) {
  if (field.size == 8) {
    double v;
    std::memcpy(&v, p, 8);
    return v;
  }
  float v;
  std::memcpy(&v, p, 4);
  return v;
}

}  // namespace

std::vector<std::array<double, 2>> ParsePcdPoints(const std::string& text,
                                                  const std::string& path) {
  std::map<std::string, std::vector<std::string>> entries;
  size_t at = 0;
  std::string data_kind;
  int line_number = 0;
  auto fail = [&](const std::string& field, const std::string& expected) {
    throw InputError(path + ": line " + std::to_string(line_number) + ": " + field + ": expected " +
                     expected);
  };
  static const std::set<std::string> kKeys = {"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                              "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  while (data_kind.empty()) {
    const size_t end = text.find('\n', at);
    if (end == std::string::npos) fail("DATA", "a header ending in a DATA line");
    std::string line = text.substr(at, end - at);
    at = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key, word;
    words >> key;
    std::vector<std::string> values;
    while (words >> word) values.push_back(word);
    if (kKeys.count(key) == 0)
      fail(EscapeNonPrintable(key),
           "a header entry of PCD v0.7 (VERSION, FIELDS, SIZE, TYPE, "
           "COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS, DATA)");
    if (entries.count(key)) fail(key, "each header entry once");
    entries[key] = values;
    if (key == "DATA") data_kind = values.size() == 1 ? values[0] : "?";
  }
  auto integer = [&](const std::string& key, long low, long high) {
    const auto it = entries.find(key);
    if (it == entries.end() || it->second.size() != 1) fail(key, "one integer");
    const std::optional<double> v = Number(it->second[0]);
    if (!v || *v != std::floor(*v) || *v < low || *v > high)
      fail(key, "an integer from " + std::to_string(low) + " to " + std::to_string(high));
    return static_cast<long>(*v);
  };
  const auto names = entries.find("FIELDS");
  if (names == entries.end() || names->second.empty() || names->second.size() > 64)
    fail("FIELDS", "1 to 64 field names");
  const size_t n = names->second.size();
  const auto sizes = entries.find("SIZE");
  const auto types = entries.find("TYPE");
  const auto counts = entries.find("COUNT");
  if (sizes == entries.end() || sizes->second.size() != n) fail("SIZE", "one size a field");
  if (types == entries.end() || types->second.size() != n) fail("TYPE", "one type a field");
  if (counts != entries.end() && counts->second.size() != n) fail("COUNT", "one count a field");
  std::vector<Field> fields(n);
  long point_bytes = 0, values_per_point = 0;
  const Field* x = nullptr;
  const Field* y = nullptr;
  const Field* z = nullptr;
  for (size_t i = 0; i < n; ++i) {
    Field& f = fields[i];
    f.name = names->second[i];
    const std::string& size = sizes->second[i];
    const std::string& type = types->second[i];
    if (size != "1" && size != "2" && size != "4" && size != "8") fail("SIZE", "1, 2, 4 or 8");
    if (type != "I" && type != "U" && type != "F") fail("TYPE", "I, U or F");
    if (type == "F" && size != "4" && size != "8") fail("TYPE", "F with SIZE 4 or 8");
    f.size = size[0] - '0';
    f.type = type[0];
    if (counts != entries.end()) {
      const std::optional<double> c = Number(counts->second[i]);
      if (!c || *c != std::floor(*c) || *c < 1 || *c > 65536) fail("COUNT", "1 to 65536");
      f.count = static_cast<long>(*c);
    }
    f.byte_offset = point_bytes;
    f.value_offset = values_per_point;
    point_bytes += f.size * f.count;
    values_per_point += f.count;
    const bool scalar_float = f.type == 'F' && f.count == 1;
    if (scalar_float && f.name == "x") x = &f;
    if (scalar_float && f.name == "y") y = &f;
    if (scalar_float && f.name == "z") z = &f;
  }
  if (!x || !y) fail("FIELDS", "x and y, one float each");
  const long width = integer("WIDTH", 0, 100000000);
  const long height = integer("HEIGHT", 1, 100000000);
  const long points = integer("POINTS", 0, 100000000);
  if (width * height != points) fail("POINTS", "WIDTH x HEIGHT");
  if (entries.count("VIEWPOINT")) {
    const auto& v = entries["VIEWPOINT"];
    if (v.size() != 7) fail("VIEWPOINT", "7 numbers (tx ty tz qw qx qy qz)");
    for (const std::string& value : v) {
      const std::optional<double> number = Number(value);
      if (!number || !std::isfinite(*number)) fail("VIEWPOINT", "7 finite numbers");
    }
  }

  std::vector<std::array<double, 3>> xyz(static_cast<size_t>(points));
  const size_t remaining = text.size() - at;
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(text.data()) + at;
  if (data_kind == "ascii") {
    std::istringstream rows(text.substr(at));
    std::string row;
    std::vector<double> values;
    for (long p = 0; p < points; ++p) {
      ++line_number;
      if (!std::getline(rows, row)) fail("DATA", std::to_string(points) + " point lines");
      std::istringstream tokens(row);
      std::string token;
      values.clear();
      while (tokens >> token) {
        const std::optional<double> v = Number(token);
        if (!v) fail("point", "numbers, got \"" + EscapeNonPrintable(token) + "\"");
        values.push_back(*v);
      }
      if (static_cast<long>(values.size()) != values_per_point)
        fail("point",
             std::to_string(values_per_point) + " values, got " + std::to_string(values.size()));
      // A 4-byte float field holds float values, whatever digits the line has.
      auto value = [&](const Field& f) {
        const double v = values[f.value_offset];
        return f.size == 4 ? static_cast<double>(static_cast<float>(v)) : v;
      };
      xyz[p] = {value(*x), value(*y), z ? value(*z) : 0.0};
    }
  } else if (data_kind == "binary") {
    if (remaining / static_cast<size_t>(point_bytes) < static_cast<size_t>(points))
      fail("DATA", std::to_string(points * point_bytes) + " bytes of binary points, the file has " +
                       std::to_string(remaining));
    for (long p = 0; p < points; ++p) {
      const std::uint8_t* record = bytes + p * point_bytes;
      xyz[p] = {Value(record + x->byte_offset, *x), Value(record + y->byte_offset, *y),
                z ? Value(record + z->byte_offset, *z) : 0.0};
    }
  } else if (data_kind == "binary_compressed") {
    if (remaining < 8) fail("DATA", "the compressed and uncompressed sizes");
    std::uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, bytes, 4);
    std::memcpy(&uncompressed, bytes + 4, 4);
    const auto expected = static_cast<std::uint64_t>(points * point_bytes);
    if (uncompressed != expected)
      fail("DATA", "an uncompressed size of POINTS x point size = " + std::to_string(expected) +
                       " bytes, got " + std::to_string(uncompressed));
    if (compressed > remaining - 8) fail("DATA", "the compressed bytes the header claims");
    std::vector<std::uint8_t> planar(uncompressed);
    if (uncompressed > 0 && !LzfDecompress(bytes + 8, compressed, planar.data(), planar.size()))
      fail("DATA", "LZF data that decompresses to " + std::to_string(uncompressed) + " bytes");
    // Field-major: field f's values of every point, then the next field's.
    auto planar_value = [&](const Field& f, long p) {
      return Value(planar.data() + f.byte_offset * points + p * f.size * f.count, f);
    };
    for (long p = 0; p < points; ++p)
      xyz[p] = {planar_value(*x, p), planar_value(*y, p), z ? planar_value(*z, p) : 0.0};
  } else {
    fail("DATA", "ascii, binary or binary_compressed");
  }

  std::vector<std::array<double, 2>> returns;
  for (long p = 0; p < points; ++p) {
    const auto& q = xyz[p];
    if (!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2])) continue;
    if (q[0] == 0.0 && q[1] == 0.0 && q[2] == 0.0) continue;
    if (std::abs(q[2]) > 1e-6)
      throw InputError(path + ": point " + std::to_string(p) +
                       ": z: expected a 2-D scan (z = 0), got " + std::to_string(q[2]));
    returns.push_back({q[0], q[1]});
  }
  return returns;
}

std::vector<std::array<double, 2>> ReadPcdPoints(const std::string& path) {
  return ParsePcdPoints(ReadWholeFile(path, "PCD file"), path);
}

}  // namespace lkcalib
