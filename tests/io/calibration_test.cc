// Reading lkcalib-calibration/1 strictly: transforms, the covariance, rt-depth's
// depth_correction, and one-line errors naming the file, the method and the field.
#include "lkcalib/io/calibration.h"

#include <gtest/gtest.h>

#include "lkcalib/common/error.h"

namespace lkcalib {
namespace {

constexpr char kTwoMethods[] =
    "format: lkcalib-calibration/1\n"
    "methods:\n"
    "  rt:\n"
    "    R: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
    "    t: [0.1, -0.2, 0.05]\n"
    "  rt-depth:\n"
    "    R: [0, -1, 0, 1, 0, 0, 0, 0, 1]\n"
    "    t: [0.01, 0.02, 0.03]\n"
    "    depth_correction:\n"
    "      scale: 1.0123\n"
    "      disparity_offset_px: -0.21\n"
    "      baseline_focal: 43.186\n"
    "      std_dev: {scale: 0.001, disparity_offset_px: 0.01}\n";

std::string Failure(const std::string& text) {
  try {
    ParseCalibration(text, "cal.yaml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(CalibrationFile, ReadsEveryMethodAndTheDepthCorrection) {
  const CalibrationFile file = ParseCalibration(kTwoMethods, "cal.yaml");
  ASSERT_EQ(file.methods.size(), 2u);
  EXPECT_EQ(file.methods[0].name, "rt");
  EXPECT_FALSE(file.methods[0].depth_correction.has_value());
  EXPECT_DOUBLE_EQ(file.methods[0].depth_from_laser.translation.y(), -0.2);
  const CalibratedMethod& depth = file.Method("rt-depth", "--method");
  ASSERT_TRUE(depth.depth_correction.has_value());
  EXPECT_DOUBLE_EQ(depth.depth_correction->scale, 1.0123);
  EXPECT_DOUBLE_EQ(depth.depth_correction->disparity_offset_px, -0.21);
  EXPECT_DOUBLE_EQ(depth.baseline_focal, 43.186);
  EXPECT_DOUBLE_EQ(depth.depth_from_laser.rotation(0, 1), -1.0);
}

TEST(CalibrationFile, AMissingMethodNamesTheOnesThereAre) {
  const CalibrationFile file = ParseCalibration(kTwoMethods, "cal.yaml");
  try {
    file.Method("beam", "--method");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("cal.yaml: methods: --method asked for method "
                        "'beam', the file has rt, rt-depth"),
              std::string::npos)
        << error.what();
  }
}

TEST(CalibrationFile, BadFieldsAreNamed) {
  std::string text = kTwoMethods;
  EXPECT_NE(Failure("format: lkcalib-calibration/2\nmethods: {}\n").find("format"),
            std::string::npos);
  std::string no_offset = text;
  no_offset.replace(no_offset.find("      disparity_offset_px: -0.21\n"), 32, "");
  EXPECT_NE(Failure(no_offset).find("methods.rt-depth.depth_correction"), std::string::npos)
      << Failure(no_offset);
  std::string nan_scale = text;
  nan_scale.replace(nan_scale.find("1.0123"), 6, ".nan");
  EXPECT_NE(Failure(nan_scale).find("methods.rt-depth.depth_correction.scale"), std::string::npos)
      << Failure(nan_scale);
  std::string not_rotation = text;
  not_rotation.replace(not_rotation.find("[1, 0, 0, 0, 1"), 14, "[2, 0, 0, 0, 1");
  EXPECT_NE(Failure(not_rotation).find("methods.rt.R"), std::string::npos) << Failure(not_rotation);
}

}  // namespace
}  // namespace lkcalib
