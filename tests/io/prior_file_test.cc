// lkcalib-prior/1 (io/prior_file.h): the nominal transform and its 1-sigmas, and every bad
// file a one-line error naming the field.
#include "lkcalib/io/prior_file.h"

#include <gtest/gtest.h>

#include <cmath>

#include "testing/errors.h"

namespace lkcalib {
namespace {

const std::string kPrior = R"(format: lkcalib-prior/1
parent_frame: camera
R: [0, -1, 0, 0, 0, -1, 1, 0, 0]
t: [0.0, 0.075, -0.02]
sigma_t_m: [1.0, 0.005, 1.0]
sigma_rot_deg: [1, 90, 1]
source: "tape measure"
)";

TEST(PriorFile, ReadsTheTransformAndItsSigmasInRadians) {
  const PriorFile file = ParsePriorFile(kPrior, "prior.yaml");
  EXPECT_EQ(file.parent_frame, "camera");
  EXPECT_EQ(file.note, "tape measure");
  EXPECT_DOUBLE_EQ(file.prior.parent_from_child.translation.y(), 0.075);
  EXPECT_DOUBLE_EQ(file.prior.parent_from_child.rotation(2, 0), 1.0);
  EXPECT_DOUBLE_EQ(file.prior.sigma_translation.y(), 0.005);
  EXPECT_NEAR(file.prior.sigma_rotation.y(), M_PI / 2, 1e-12);
  EXPECT_EQ(file.prior.source, "prior.yaml");
}

TEST(PriorFile, BadFilesNameTheField) {
  const auto replaced = [](const std::string& from, const std::string& to) {
    std::string text = kPrior;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  const struct {
    std::string text, expected;
  } cases[] = {
      {replaced("lkcalib-prior/1", "lkcalib-prior/2"),
       "prior.yaml: format: expected 'lkcalib-prior/1'"},
      {replaced("parent_frame: camera", "parent_frame: base_link"),
       "prior.yaml: parent_frame: expected depth or camera"},
      {replaced("[1.0, 0.005, 1.0]", "[1.0, 0.005]"), "prior.yaml: sigma_t_m: expected 3 values"},
      {replaced("[1.0, 0.005, 1.0]", "[1.0, 0, 1.0]"), "prior.yaml: sigma_t_m"},
      {replaced("[0, -1, 0, 0, 0, -1, 1, 0, 0]", "[0, -1, 0, 0, 0, -1, 1, 0, 1]"),
       "prior.yaml: R: expected a rotation matrix"},
      {replaced("t: [0.0, 0.075, -0.02]\n", ""), "prior.yaml: t: missing key 't'"},
      {replaced("source:", "sauce:"), "prior.yaml: sauce: unknown key"},
      {replaced("sigma_rot_deg: [1, 90, 1]\n", ""), "prior.yaml: sigma_rot_deg: missing key"},
  };
  for (const auto& c : cases) {
    const std::string error = testing::InputErrorOf([&] { ParsePriorFile(c.text, "prior.yaml"); });
    EXPECT_NE(error.find(c.expected), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace lkcalib
