// The depth unit's files (io/depth_unit_file.h): lkcalib-depth-unit/1 with its PFM map read
// back as written, the Kinect toolbox's OpenCV YAML read as the toolbox writes it (a small
// file in its layout, and the real unit's result when ../shared is there), and the errors.
#include "lkcalib/io/depth_unit_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "testing/errors.h"
#include "testing/files.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;
using testing::InputErrorOf;
using testing::TempFolder;

const char kToolboxSmall[] = R"(%YAML:1.0
dK: !!opencv-matrix
   rows: 3
   cols: 3
   dt: f
   data: [ 586.450240, 0.000000, 1.5, 0.000000, 583.951573, 1.0, 0.000000, 0.000000, 1.000000 ]
dkc: !!opencv-matrix
   rows: 1
   cols: 5
   dt: f
   data: [ 0.055624, -0.110859, -0.002227, -0.004955, 0.000000 ]
dR: !!opencv-matrix
   rows: 3
   cols: 3
   dt: f
   data: [ 0.999987, -0.002177, 0.004673, 0.002255, 0.999856, -0.016820, -0.004636, 0.016830, 0.999848 ]
dt: !!opencv-matrix
   rows: 3
   cols: 1
   dt: f
   data: [ -0.024883, 0.000514, -0.002233 ]
dc: !!opencv-matrix
   rows: 1
   cols: 2
   dt: f
   data: [ 3.124994, -0.002859 ]
dc_alpha: !!opencv-matrix
   rows: 1
   cols: 2
   dt: f
   data: [ 2.633635, 0.003853 ]
dc_beta: !!opencv-matrix
   rows: 3
   cols: 4
   dt: f
   data: [ 1.2, 0.45, 0.06, -0.21, 1.0, 0.0, -0.7, 2.5, 0.1, 0.2, 0.3, 0.4 ]
depth_error_var: !!opencv-matrix
   rows: 1
   cols: 1
   dt: f
   data: [ 0.797497 ]
err_dK: !!opencv-matrix
   rows: 3
   cols: 3
   dt: f
   data: [ 0.560565, 0.000000, 0.169553, 0.000000, 0.581364, 0.206515, 0.000000, 0.000000, 1.000000 ]
err_dc: !!opencv-matrix
   rows: 1
   cols: 2
   dt: f
   data: [ 0.001188, 0.000001 ]
)";

TEST(KinectToolboxYaml, ReadsTheToolboxLayout) {
  const KinectToolboxCalibration c = ParseKinectToolboxYaml(kToolboxSmall, "small.yml");
  const DepthUnit& unit = c.depth;
  EXPECT_EQ(unit.camera.width, 4);  // the map's size
  EXPECT_EQ(unit.camera.height, 3);
  EXPECT_DOUBLE_EQ(unit.camera.fx, 586.450240);
  EXPECT_DOUBLE_EQ(unit.camera.cy, 1.0);
  EXPECT_EQ(unit.camera.distortion, LensDistortion::kBrownConrady);
  EXPECT_DOUBLE_EQ(unit.camera.coefficients[3], -0.004955);
  EXPECT_DOUBLE_EQ(unit.c0, 3.124994);
  EXPECT_DOUBLE_EQ(unit.c1, -0.002859);
  ASSERT_TRUE(unit.distortion);
  EXPECT_DOUBLE_EQ(unit.distortion->alpha1, 0.003853);
  EXPECT_FLOAT_EQ(unit.distortion->beta[7], 2.5f);    // row-major: row 1, column 3
  EXPECT_TRUE(std::isnan(unit.distortion->beta[4]));  // exactly 1.0: never fitted
  EXPECT_EQ(c.unknown_map_pixels, 1);
  EXPECT_NEAR(*unit.sigmas.fx, 0.560565 / 3, 1e-12);  // err_* are 3 sigma
  EXPECT_NEAR(*unit.sigmas.c0, 0.001188 / 3, 1e-12);
  ASSERT_TRUE(c.camera_from_depth);
  EXPECT_NEAR(c.camera_from_depth->translation.x(), -0.024883, 1e-12);
  EXPECT_NEAR((c.camera_from_depth->rotation * c.camera_from_depth->rotation.transpose() -
               Eigen::Matrix3d::Identity())
                  .norm(),
              0.0, 1e-12);
  EXPECT_FALSE(c.color);
  // The depth unit reader takes the same file.
  EXPECT_DOUBLE_EQ(ParseDepthUnit(kToolboxSmall, "small.yml").c0, 3.124994);
}

TEST(DepthUnitFile, WrittenAndReadBack) {
  TempFolder folder;
  DepthUnit unit = ParseKinectToolboxYaml(kToolboxSmall, "small.yml").depth;
  unit.source = "test";
  WriteDepthUnit(folder.Path("unit.yaml"), unit);
  EXPECT_TRUE(fs::exists(folder.Path("unit.pfm")));
  const DepthUnit back = ReadDepthUnit(folder.Path("unit.yaml"));
  EXPECT_EQ(back.camera.fx, unit.camera.fx);
  EXPECT_EQ(back.camera.coefficients, unit.camera.coefficients);
  EXPECT_EQ(back.c0, unit.c0);
  EXPECT_EQ(back.c1, unit.c1);
  EXPECT_EQ(back.sigmas.c1, unit.sigmas.c1);
  ASSERT_TRUE(back.distortion);
  EXPECT_EQ(back.distortion->alpha0, unit.distortion->alpha0);
  for (size_t i = 0; i < unit.distortion->beta.size(); ++i) {
    const float a = unit.distortion->beta[i], b = back.distortion->beta[i];
    EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << i;
  }
}

TEST(DepthUnitFile, PfmRowsRunFromTheBottom) {
  // A 2 x 2 map whose file rows are bottom first, written here byte by byte as netpbm's
  // description says, big-endian (a positive scale).
  std::string bytes = "Pf\n2 2\n1.0\n";
  for (const float value : {3.0f, 4.0f, 1.0f, 2.0f}) {  // file row 0 = image row 1
    std::uint32_t word;
    std::memcpy(&word, &value, 4);
    for (int shift = 24; shift >= 0; shift -= 8) bytes += static_cast<char>((word >> shift) & 0xFF);
  }
  const std::vector<float> map = ParsePfm(bytes, "m.pfm", 2, 2);
  EXPECT_EQ(map, (std::vector<float>{1.0f, 2.0f, 3.0f, 4.0f}));
  EXPECT_EQ(ParsePfm(FormatPfm(map, 2, 2), "again.pfm", 2, 2), map);
}

TEST(DepthUnitFile, BadInputNamesTheFileAndField) {
  std::string text = kToolboxSmall;
  const std::string dt = "dt: f\n   data: [ 3.124994";
  const size_t at = text.find(dt);
  ASSERT_NE(at, std::string::npos);
  std::string bad = text;
  bad.replace(at, 5, "dt: u");
  EXPECT_NE(InputErrorOf([&] {
              ParseKinectToolboxYaml(bad, "b.yml");
            }).find("b.yml: dc.dt: expected f or d"),
            std::string::npos);
  bad = text;
  bad.replace(text.find("rows: 3\n   cols: 4"), 18, "rows: 2\n   cols: 4");
  EXPECT_NE(InputErrorOf([&] { ParseKinectToolboxYaml(bad, "b.yml"); }).find("dc_beta.data"),
            std::string::npos);
  bad = text;
  bad.replace(bad.find("-0.002859"), 9, "0.0028590");
  EXPECT_NE(InputErrorOf([&] { ParseDepthUnit(bad, "b.yml"); }).find("c1 < 0"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] {
              ParseDepthUnit("format: lkcalib-depth-unit/9\n", "u.yaml");
            }).find("u.yaml: format: expected lkcalib-depth-unit/1"),
            std::string::npos);
  EXPECT_NE(InputErrorOf([&] { ParseDepthUnit("a: 1\n", "u.yaml"); }).find("u.yaml: format"),
            std::string::npos);
  TempFolder folder;
  std::ofstream(folder.Path("u.yaml"))
      << "format: lkcalib-depth-unit/1\ncamera: {width: 2, height: 2, fx: 500, fy: 500, cx: 1, "
         "cy: 1}\ndisparity: {c0: 3.1, c1: -0.0028}\ndisparity_distortion: {map: m.pfm, alpha: "
         "[2.6, 0.004]}\n";
  std::ofstream(folder.Path("m.pfm"), std::ios::binary) << "Pf\n2 2\n-1\n" << std::string(12, '\0');
  EXPECT_NE(InputErrorOf([&] {
              ReadDepthUnit(folder.Path("u.yaml"));
            }).find("m.pfm: PFM raster: expected 16 bytes"),
            std::string::npos);
  std::ofstream(folder.Path("m.pfm"), std::ios::binary) << "Pf\n3 2\n-1\n" << std::string(24, '\0');
  EXPECT_NE(
      InputErrorOf([&] { ReadDepthUnit(folder.Path("u.yaml")); }).find("PFM size: expected 2 x 2"),
      std::string::npos);
}

// The real unit of ../shared/data/real/kinect_herrera: both of the toolbox's results.
TEST(KinectToolboxYaml, TheRealUnitsResults) {
  const fs::path folder =
      fs::path(LKCALIB_SOURCE_DIR) / ".." / "shared" / "data" / "real" / "kinect_herrera";
  if (!fs::exists(folder / "full_set.yml")) GTEST_SKIP() << folder << " is absent";
  for (const char* name : {"full_set.yml", "small_set.yml"}) {
    const KinectToolboxCalibration c = ReadKinectToolboxYaml((folder / name).string());
    EXPECT_EQ(c.depth.camera.width, 640) << name;
    EXPECT_EQ(c.depth.camera.height, 480);
    EXPECT_NEAR(c.depth.camera.fx, 583.0, 8.0);  // 586.45 full set, 579.83 small set
    ASSERT_TRUE(c.depth.distortion);
    EXPECT_GT(c.depth.distortion->KnownPixels(), 300000);
    ASSERT_TRUE(c.color);
    EXPECT_EQ(c.color->width, 1280);
    EXPECT_EQ(c.color->height, 1024);
    ASSERT_TRUE(c.camera_from_depth);
    EXPECT_NEAR(c.camera_from_depth->translation.norm(), 0.025, 0.003);
    // Depth at 2 m through the model: the raw value there is about 1000 kdu.
    EXPECT_NEAR(c.depth.RawOf(2.0), 918, 30);
  }
  for (const char* name :
       {"pjinkim_02_disparity_distortion.yml", "xw1120_disparity_distortion.yml"}) {
    const KinectToolboxCalibration c =
        ReadKinectToolboxYaml((folder / "other_units" / name).string());
    EXPECT_FALSE(c.intrinsics_in_file);
    ASSERT_TRUE(c.depth.distortion);
    EXPECT_GT(c.unknown_map_pixels, 0) << name;  // their never-fitted pixels hold 1.0
  }
}

}  // namespace
}  // namespace lkcalib
