// The field tables of io/yaml_section.h: defaults kept and recorded, required keys, ranges
// of numbers and of a list's values, non-negative seeds, unknown keys; each failure one
// line naming the file and the dotted field.
#include "lkcalib/io/yaml_section.h"

#include <gtest/gtest.h>

#include "testing/errors.h"

namespace lkcalib {
namespace {

struct Options {
  double sigma = 0.02;
  int count = 3;
  std::uint64_t seed = 7;
  bool verbose = false;
  std::string name = "default";
  std::vector<double> distances;
};

const YamlFieldTable<Options> kFields = {
    {"sigma", &Options::sigma, "noise (m)", 0.0, 0.5},
    {"count", &Options::count, "how many", 1, 10},
    {"seed", &Options::seed, "seed", 0, 1000},
    {"verbose", &Options::verbose, "talk"},
    {"name", &Options::name, "a word"},
    {"distances", &Options::distances, "distances (m)", 0.3, 10.0, kRequired},
};

Options Read(const std::string& text, YAML::Node* resolved) {
  const YAML::Node node = LoadYamlString(text, "opts.yaml");
  const YamlContext context("opts.yaml", "");
  Options options;
  YamlSection(node["section"], context, "section", KeysOf(kFields), *resolved)
      .Read(kFields, &options);
  return options;
}

std::string ErrorOf(const std::string& text) {
  return testing::InputErrorOf([&] {
    YAML::Node resolved(YAML::NodeType::Map);
    Read(text, &resolved);
  });
}

TEST(YamlSection, AbsentKeysKeepTheirDefaultsAndEveryValueIsRecorded) {
  YAML::Node resolved(YAML::NodeType::Map);
  const Options options = Read("section: {distances: [0.5, 2], count: 4}\n", &resolved);
  EXPECT_EQ(options.count, 4);
  EXPECT_DOUBLE_EQ(options.sigma, 0.02);
  EXPECT_EQ(options.seed, 7u);
  EXPECT_EQ(options.name, "default");
  EXPECT_EQ(options.distances, (std::vector<double>{0.5, 2.0}));
  EXPECT_DOUBLE_EQ(resolved["sigma"].as<double>(), 0.02);
  EXPECT_EQ(resolved["count"].as<int>(), 4);
  EXPECT_EQ(resolved["seed"].as<std::uint64_t>(), 7u);
  EXPECT_EQ(resolved["distances"].size(), 2u);
  // The table's order is the record's order.
  std::vector<std::string> keys;
  for (const auto& entry : resolved) keys.push_back(entry.first.as<std::string>());
  EXPECT_EQ(keys, (std::vector<std::string>{"sigma", "count", "seed", "verbose", "name",
                                            "distances"}));
}

TEST(YamlSection, EachFailureNamesTheFileAndTheDottedField) {
  EXPECT_EQ(ErrorOf("section: {count: 2}\n"),
            "opts.yaml: section.distances: missing key 'distances'");
  EXPECT_EQ(ErrorOf("section: {distances: [1], sigma: 0.6}\n"),
            "opts.yaml: section.sigma: expected 0..0.5, got 0.59999999999999998");
  EXPECT_EQ(ErrorOf("section: {distances: [1], count: 11}\n"),
            "opts.yaml: section.count: expected 1..10, got 11");
  EXPECT_EQ(ErrorOf("section: {distances: [1], seed: -1}\n"),
            "opts.yaml: section.seed: expected 0..1000, got -1");
  EXPECT_EQ(ErrorOf("section: {distances: [1, 0.2]}\n"),
            "opts.yaml: section.distances: values in [0.3, 10], got 0.20000000000000001");
  EXPECT_NE(ErrorOf("section: {distances: []}\n").find("section.distances: expected a non-empty"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("section: {distances: [1], sigm: 0.1}\n"),
            "opts.yaml: section.sigm: unknown key");
  EXPECT_NE(ErrorOf("section: {distances: [1], verbose: maybe}\n").find("section.verbose"),
            std::string::npos);
}

}  // namespace
}  // namespace lkcalib
