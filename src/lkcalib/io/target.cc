#include "lkcalib/io/target.h"

#include <sstream>
#include <utility>

#include "lkcalib/common/format.h"
#include "lkcalib/io/read_file.h"
#include "lkcalib/io/yaml_section.h"

namespace lkcalib {
namespace {

// Code counts of the dictionaries a board may name: OpenCV's predefined ArUco
// dictionaries (aruco/dictionary.hpp, in its PREDEFINED_DICTIONARY_NAME order, which
// ArucoDictionaryIndex gives) and libapriltag's families.
struct NamedDictionary {
  const char* name;
  int codes;
};
constexpr NamedDictionary kArucoDictionaries[] = {
    {"DICT_4X4_50", 50},        {"DICT_4X4_100", 100},         {"DICT_4X4_250", 250},
    {"DICT_4X4_1000", 1000},    {"DICT_5X5_50", 50},           {"DICT_5X5_100", 100},
    {"DICT_5X5_250", 250},      {"DICT_5X5_1000", 1000},       {"DICT_6X6_50", 50},
    {"DICT_6X6_100", 100},      {"DICT_6X6_250", 250},         {"DICT_6X6_1000", 1000},
    {"DICT_7X7_50", 50},        {"DICT_7X7_100", 100},         {"DICT_7X7_250", 250},
    {"DICT_7X7_1000", 1000},    {"DICT_ARUCO_ORIGINAL", 1024}, {"DICT_APRILTAG_16h5", 30},
    {"DICT_APRILTAG_25h9", 35}, {"DICT_APRILTAG_36h10", 2320}, {"DICT_APRILTAG_36h11", 587}};
constexpr NamedDictionary kTagFamilies[] = {{"tag36h11", 587}, {"tag25h9", 35}, {"tag16h5", 30}};

template <size_t N>
int CodesOf(const NamedDictionary (&dictionaries)[N], const std::string& name) {
  for (const NamedDictionary& d : dictionaries) {
    if (name == d.name) return d.codes;
  }
  return 0;
}

template <size_t N>
std::string NamesOf(const NamedDictionary (&dictionaries)[N]) {
  std::string names;
  for (const NamedDictionary& d : dictionaries)
    names += (names.empty() ? "" : ", ") + std::string(d.name);
  return names;
}

}  // namespace

int ArucoDictionaryIndex(const std::string& name) {
  for (size_t i = 0; i < std::size(kArucoDictionaries); ++i) {
    if (name == kArucoDictionaries[i].name) return static_cast<int>(i);
  }
  return -1;
}

int AprilTagFamilyCodes(const std::string& name) { return CodesOf(kTagFamilies, name); }

std::string DictionaryShortfall(const BoardTarget& board) {
  if (board.kind == BoardTarget::Kind::kCharuco) {
    const int codes = CodesOf(kArucoDictionaries, board.dictionary);
    const int markers = board.rows * board.cols / 2;  // the white squares carry the markers
    if (markers <= codes) return "";
    return board.dictionary + " has " + std::to_string(codes) + " markers, the board needs " +
           std::to_string(markers);
  }
  if (board.kind == BoardTarget::Kind::kAprilgrid) {
    const int codes = AprilTagFamilyCodes(board.dictionary);
    const int tags = board.rows * board.cols;
    if (tags <= codes) return "";
    return board.dictionary + " has " + std::to_string(codes) + " tags, the grid needs " +
           std::to_string(tags);
  }
  return "";
}

namespace {

void Require(const YamlSection& section, const char* key, const std::string& kind) {
  if (!section.Has(key)) section.context().Fail(key, "missing key (a " + kind + " needs it)");
}

}  // namespace

const char* ToString(BoardTarget::Kind kind) {
  static constexpr const char* kNames[] = {"chessboard", "charuco", "aprilgrid"};  // Kind's order
  return kNames[static_cast<int>(kind)];
}

std::vector<Eigen::Vector3d> BoardTarget::Points() const {
  std::vector<Eigen::Vector3d> points;
  if (kind == Kind::kAprilgrid) {
    const double pitch = (1.0 + spacing) * tag;
    const double corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        for (const auto& corner : corners)
          points.emplace_back(c * pitch + corner[0] * tag, r * pitch + corner[1] * tag, 0.0);
      }
    }
    return points;
  }
  const int offset = kind == Kind::kCharuco ? 1 : 0;  // ChArUco: the squares' inner corners
  const int point_rows = rows - offset, point_cols = cols - offset;
  for (int r = 0; r < point_rows; ++r) {
    for (int c = 0; c < point_cols; ++c)
      points.emplace_back((c + offset) * square, (r + offset) * square, 0.0);
  }
  return points;
}

BoardTarget ParseTarget(const std::string& text, const std::string& source) {
  const YAML::Node root = LoadYamlMap(text, source, "a board description");
  const YamlContext context(source, "");
  YAML::Node resolved(YAML::NodeType::Map);
  const YamlSection top(root, context, "",
                        {"format", "kind", "rows", "cols", "square", "marker", "tag", "spacing",
                         "dictionary", "description"},
                        resolved);
  Require(top, "format", "board file");
  std::string format, kind;
  top.Get("format", &format);
  if (format != "lkcalib-target/1")
    context.Fail("format", "expected 'lkcalib-target/1', got '" + format + "'");
  Require(top, "kind", "board file");
  top.Get("kind", &kind);
  BoardTarget target;
  if (kind == "chessboard") {
    target.kind = BoardTarget::Kind::kChessboard;
  } else if (kind == "charuco") {
    target.kind = BoardTarget::Kind::kCharuco;
  } else if (kind == "aprilgrid") {
    target.kind = BoardTarget::Kind::kAprilgrid;
  } else {
    context.Fail("kind", "expected chessboard, charuco or aprilgrid, got '" + kind + "'");
  }
  // OpenCV's chessboard detector needs 3 x 3 inner corners (findChessboardCorners refuses
  // fewer); a ChArUco board 2 x 2 squares (one corner); an aprilgrid one tag.
  const int fewest = target.kind == BoardTarget::Kind::kChessboard ? 3
                     : target.kind == BoardTarget::Kind::kCharuco  ? 2
                                                                   : 1;
  for (const char* key : {"rows", "cols"}) Require(top, key, kind);
  top.Get("rows", &target.rows, fewest, 1000);
  top.Get("cols", &target.cols, fewest, 1000);
  const auto only = [&](std::initializer_list<const char*> keys, const char* what) {
    for (const char* key : {"square", "marker", "tag", "spacing", "dictionary"}) {
      bool allowed = false;
      for (const char* k : keys) allowed = allowed || std::string(k) == key;
      if (!allowed && top.Has(key)) context.Fail(key, std::string("not a key of ") + what);
    }
  };
  if (target.kind == BoardTarget::Kind::kChessboard) {
    only({"square"}, "a chessboard");
    Require(top, "square", kind);
    top.Get("square", &target.square, 1e-4, 1.0);
  } else if (target.kind == BoardTarget::Kind::kCharuco) {
    only({"square", "marker", "dictionary"}, "a ChArUco board");
    for (const char* key : {"square", "marker", "dictionary"}) Require(top, key, kind);
    top.Get("square", &target.square, 1e-4, 1.0);
    top.Get("marker", &target.marker, 1e-4, 1.0);
    top.Get("dictionary", &target.dictionary);
    if (!(target.marker < target.square))
      context.Fail("marker", "expected a marker smaller than its square (" +
                                 RoundTrip(target.square) + " m)");
    const int codes = CodesOf(kArucoDictionaries, target.dictionary);
    if (codes == 0)
      context.Fail("dictionary", "expected one of " + NamesOf(kArucoDictionaries) + ", got '" +
                                     target.dictionary + "'");
    const std::string shortfall = DictionaryShortfall(target);
    if (!shortfall.empty()) context.Fail("dictionary", shortfall);
  } else {
    only({"tag", "spacing", "dictionary"}, "an aprilgrid");
    for (const char* key : {"tag", "spacing"}) Require(top, key, kind);
    target.dictionary = "tag36h11";  // Kalibr's aprilgrid
    top.Get("tag", &target.tag, 1e-4, 1.0);
    top.Get("spacing", &target.spacing, 0.0, 10.0);
    top.Get("dictionary", &target.dictionary);
    const int codes = AprilTagFamilyCodes(target.dictionary);
    if (codes == 0)
      context.Fail("dictionary", "expected one of " + NamesOf(kTagFamilies) + ", got '" +
                                     target.dictionary + "'");
    const std::string shortfall = DictionaryShortfall(target);
    if (!shortfall.empty()) context.Fail("dictionary", shortfall);
  }
  return target;
}

BoardTarget ReadTarget(const std::string& path) {
  return ParseTarget(ReadWholeFile(path, "board file"), path);
}

std::string FormatTarget(const BoardTarget& target) {
  std::ostringstream out;
  out << "format: lkcalib-target/1\nkind: " << ToString(target.kind) << "\nrows: " << target.rows
      << "\ncols: " << target.cols << "\n";
  if (target.kind == BoardTarget::Kind::kAprilgrid) {
    out << "tag: " << RoundTrip(target.tag) << "   # m\nspacing: " << RoundTrip(target.spacing)
        << "   # of the tag's side\n";
  } else {
    out << "square: " << RoundTrip(target.square) << "   # m\n";
  }
  if (target.kind == BoardTarget::Kind::kCharuco)
    out << "marker: " << RoundTrip(target.marker) << "   # m\n";
  if (target.kind != BoardTarget::Kind::kChessboard)
    out << "dictionary: " << target.dictionary << "\n";
  return out.str();
}

}  // namespace lkcalib
