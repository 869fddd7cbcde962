// A real capture from another team (../shared/data/real/acfr_2d_lidar_camera, see its
// README): a chessboard on a panel seen by a camera and a 2-D lidar, the board turning
// only about the vertical axis, tried as a new user would: `import --pcd --color-images`,
// `extract --camera color` with the authors' intrinsics and our target file
// (experiments/real/acfr_2d_lidar_camera/), `calibrate`. Its plane normals do not span 3-D,
// so calibrate must name the unobservable directions and the prior that fixes them; with
// that prior, x, z and the yaw come from the data. Skips when the shared folder is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/import/import_request.h"
#include "lkcalib/io/camera_info_yaml.h"
#include "lkcalib/pipeline/calibrate_correspondences.h"
#include "lkcalib/pipeline/camera_intrinsics.h"
#include "lkcalib/pipeline/extract_color.h"
#include "testing/errors.h"
#include "testing/files.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

const fs::path kConfig = fs::path(LKCALIB_SOURCE_DIR) / "experiments/real/acfr_2d_lidar_camera";

TEST(AcfrRealData, FiveBoardsFoundAndTheDegeneracyNamedThenResolvedByThePrior) {
  const fs::path folder =
      fs::path(LKCALIB_SOURCE_DIR) / ".." / "shared" / "data" / "real" / "acfr_2d_lidar_camera";
  if (!fs::is_directory(folder)) GTEST_SKIP() << folder << " is absent: real-data test skipped";
  const testing::TempFolder temp("lkcalib_acfr");
  ImportRequest import;
  import.pcd = (folder / "lasers").string();
  import.color_images = (folder / "images").string();
  import.out = temp.Path("dataset");
  std::ostringstream log, notes;
  ImportToDataset(import, log, notes);
  EXPECT_NE(log.str().find("5 poses, 5 with both devices"), std::string::npos) << log.str();

  const Dataset dataset = ReadDataset(import.out);
  ColorExtractionOptions options;
  options.intrinsics = ReadCameraInfoYaml((kConfig / "camera_info.yaml").string()).camera;
  const BoardTarget target = ReadTarget((kConfig / "target.yaml").string());
  const ColorExtractionResult extraction = ExtractColorDataset(dataset, target, options);
  ASSERT_EQ(extraction.correspondences.poses.size(), 5u) << FormatColorExtractionLines(extraction);
  for (const ColorPoseExtraction& pose : extraction.poses) {
    EXPECT_EQ(pose.detection.ids.size(), 88u);  // 11 x 8 inner corners
    EXPECT_LT(pose.board.rms_px, 0.5) << "pose " << pose.id;
    EXPECT_GT(pose.line.points.size(), 20u) << "pose " << pose.id;
  }
  // The five views are too few and too central for intrinsics, and camera-intrinsics says so.
  CameraIntrinsicsRequest intrinsics;
  intrinsics.dataset = import.out;
  intrinsics.target = (kConfig / "target.yaml").string();
  intrinsics.out = temp.Path("camera.yaml");
  const IntrinsicsResult own = CalibrateDatasetIntrinsics(intrinsics, log);
  EXPECT_LT(own.rms_px, 0.5);
  ASSERT_EQ(own.warnings.size(), 2u);
  EXPECT_NE(own.warnings[0].find("top-left corner"), std::string::npos) << own.warnings[0];
  EXPECT_NE(own.warnings[1].find("5 views"), std::string::npos) << own.warnings[1];
  EXPECT_NEAR(ReadCameraInfoYaml(intrinsics.out).camera.fx, own.camera.fx, 1e-6);

  const std::string correspondences = temp.Path("corr.yaml");
  WriteCorrespondences(correspondences, extraction.correspondences);

  CalibrateRequest request;
  request.correspondences = correspondences;
  std::ostringstream out;
  const std::string refusal =
      testing::InputErrorOf([&] { CalibrateCorrespondences(request, out, notes); });
  EXPECT_NE(refusal.find("unobservable are the translation along a"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("--prior FILE"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("sigma_t_m along y"), std::string::npos) << refusal;

  request.prior = (kConfig / "prior.yaml").string();
  const CalibrationReport report = CalibrateCorrespondences(request, out, notes);
  ASSERT_TRUE(report.prior.has_value());
  const auto& c = report.prior->components;
  for (int i : {1, 3, 5}) {  // yaw, x, z (camera frame: about y, along x and z)
    EXPECT_EQ(c[static_cast<size_t>(i)].source, "data") << c[static_cast<size_t>(i)].name;
    EXPECT_LT(c[static_cast<size_t>(i)].posterior_sigma, i == 1 ? 0.01 : 0.005);
  }
  for (int i : {0, 2})
    EXPECT_EQ(c[static_cast<size_t>(i)].source, "prior") << c[static_cast<size_t>(i)].name;
  // The laser points fit the board planes about as well as the lines they lie on.
  EXPECT_LT(report.prior->point_sigma, 0.004);
}

}  // namespace
}  // namespace lkcalib
