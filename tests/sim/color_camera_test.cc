// The simulated colour camera (sim/color_camera.h) end to end, as the colour camera's issue
// asks: a camera whose intrinsics, distortion and pose are drawn here from a seeded
// generator (so they are in no file of the repository) is calibrated by camera-intrinsics
// from its own capture, then camera_from_laser from 16 poses of the paper's sampler by
// extract --camera color and rt, with a chessboard, a ChArUco board and an aprilgrid. The laser has
// no print bias in these captures: with the URG-04LX's (the paper's crenels), black
// squares bend the laser's line whichever camera sees the board; that is the paper's case
// for its modified target, not a property of the colour pipeline.
#include "sim/color_camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "lkcalib/calib/registry.h"
#include "lkcalib/geometry/transform_error.h"
#include "lkcalib/io/camera_info_yaml.h"
#include "lkcalib/io/dataset.h"
#include "lkcalib/io/png.h"
#include "lkcalib/pipeline/camera_intrinsics.h"
#include "lkcalib/pipeline/extract_color.h"
#include "sim/sim_test_util.h"

namespace lkcalib::sim {
namespace {

struct DrawnCamera {
  std::string yaml;  // the color_camera block
  PinholeCamera camera;
  RigidTransform camera_from_depth;
};

DrawnCamera DrawCamera(std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  DrawnCamera drawn;
  PinholeCamera& c = drawn.camera;
  c.width = 640, c.height = 480;
  c.fx = 540 + 30 * u(generator);
  c.fy = c.fx * (1 + 0.005 * u(generator));
  c.cx = 320 + 8 * u(generator), c.cy = 240 + 8 * u(generator);
  c.distortion = LensDistortion::kBrownConrady;
  c.coefficients = {0.12 * u(generator), 0.1 * u(generator), 0.001 * u(generator),
                    0.001 * u(generator), 0.0};
  const Eigen::Vector3d w(0.02 * u(generator), 0.02 * u(generator), 0.02 * u(generator));
  drawn.camera_from_depth.rotation = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  drawn.camera_from_depth.translation =
      Eigen::Vector3d(0.03 * u(generator), 0.02 * u(generator), 0.01 * u(generator));
  std::ostringstream yaml;
  yaml.precision(17);
  const Eigen::Matrix3d& r = drawn.camera_from_depth.rotation;
  const Eigen::Vector3d& t = drawn.camera_from_depth.translation;
  yaml << "color_camera:\n  fx: " << c.fx << "\n  fy: " << c.fy << "\n  cx: " << c.cx
       << "\n  cy: " << c.cy << "\n  distortion: [" << c.coefficients[0] << ", "
       << c.coefficients[1] << ", " << c.coefficients[2] << ", " << c.coefficients[3] << ", 0]\n"
       << "  camera_from_depth: {R: [" << r(0, 0) << ", " << r(0, 1) << ", " << r(0, 2) << ", "
       << r(1, 0) << ", " << r(1, 1) << ", " << r(1, 2) << ", " << r(2, 0) << ", " << r(2, 1)
       << ", " << r(2, 2) << "], t: [" << t.x() << ", " << t.y() << ", " << t.z() << "]}\n";
  drawn.yaml = yaml.str();
  return drawn;
}

// A config over `base` with the drawn camera and `more`, simulated into a fresh folder.
std::string SimulateWith(const std::string& name, const std::string& base,
                         const DrawnCamera& camera, const std::string& more) {
  const std::string folder = FreshFolder(name);
  const std::string config = folder + ".yaml";
  std::ofstream(config) << "format: lkcalib-sim/1\nbase: " << SourcePath(base)
                        << "\nlaser:\n  bias_black: 0.0\n  dropout_max: 0.0\n"
                        << camera.yaml << more;
  Simulate(ReadSimulationConfig(config), folder);
  return folder;
}

struct Calibrated {
  PinholeCamera drawn, found;
  TransformError error;  // rt's camera_from_laser against the truth
};

// camera-intrinsics on a capture that moves the board over the image (48 views at 0.9-1.7 m,
// where the board spans much of it, as one holds a board for intrinsics; at 1.2-2.2 m and
// 32 views the ChArUco board's 25 corners left cx's 1-sigma at 1 px), then the extrinsic
// from the paper's 16 poses with those intrinsics.
Calibrated Calibrate(const std::string& base, std::uint64_t seed) {
  const DrawnCamera drawn = DrawCamera(seed);
  const std::string intrinsics_capture = SimulateWith(
      "color_intrinsics", base, drawn,
      "poses: 48\nsampler:\n  min_distance: 0.9\n  max_distance: 1.7\n  max_azimuth_deg: 22\n"
      "  max_height_jitter: 0.35\n  max_pitch_deg: 35\n  max_yaw_deg: 40\n");
  CameraIntrinsicsRequest request;
  request.dataset = intrinsics_capture;
  request.out = intrinsics_capture + "/camera.yaml";
  std::ostringstream log;
  Calibrated result;
  result.drawn = drawn.camera;
  result.found = CalibrateDatasetIntrinsics(request, log).camera;
  const std::string capture = SimulateWith("color_extrinsic", base, drawn, "");
  const Dataset dataset = ReadDataset(capture);
  ColorExtractionOptions options;
  options.intrinsics = ReadCameraInfoYaml(request.out).camera;
  const ColorExtractionResult extraction =
      ExtractColorDataset(dataset, ReadTarget(capture + "/target.yaml"), options);
  EXPECT_EQ(extraction.correspondences.poses.size(), 16u) << FormatColorExtractionLines(extraction);
  const MethodsOutcome outcome =
      RunMethods(extraction.correspondences.poses, {"linear", "rt"}, SolverOptions());
  EXPECT_TRUE(outcome.ok()) << outcome.failure;
  if (outcome.ok())
    result.error = ErrorBetween(outcome.results[1].depth_from_laser, *dataset.CameraFromLaser());
  std::cout << base << ", camera " << seed << ": fx "
            << 100 * (result.found.fx / drawn.camera.fx - 1) << " %, fy "
            << 100 * (result.found.fy / drawn.camera.fy - 1) << " %, cx "
            << result.found.cx - drawn.camera.cx << " px, cy " << result.found.cy - drawn.camera.cy
            << " px; rt " << result.error.rotation_rad * 180 / M_PI << " deg, "
            << 1000 * result.error.translation_m << " mm from the truth\n";
  return result;
}

// The issue's tolerances: fx, fy within 0.5 %, cx, cy within 1 px, camera_from_laser within
// 0.5 deg and 10 mm.
void ExpectTheIssuesTolerances(const Calibrated& c) {
  EXPECT_NEAR(c.found.fx / c.drawn.fx, 1.0, 0.005);
  EXPECT_NEAR(c.found.fy / c.drawn.fy, 1.0, 0.005);
  EXPECT_NEAR(c.found.cx, c.drawn.cx, 1.0);
  EXPECT_NEAR(c.found.cy, c.drawn.cy, 1.0);
  EXPECT_LT(c.error.rotation_rad, 0.5 * M_PI / 180);
  EXPECT_LT(c.error.translation_m, 0.010);
}

TEST(SimulatedColorCamera, ChessboardCalibratesAnUnknownCamera) {
  ExpectTheIssuesTolerances(Calibrate("experiments/sim/paper_color_chessboard.yaml", 100));
}

// The ChArUco board (7 x 7 squares of 11 cm, 36 inner corners a view, none at the board's
// edge), on three cameras: fx, fy within 0.12 %, cx, cy within 0.9 px, the extrinsic 0.36,
// 0.20 and 0.45 deg / 5.9, 4.6, 8.2 mm from the truth. The issue's tolerances on each.
TEST(SimulatedColorCamera, CharucoCalibratesAnUnknownCamera) {
  for (std::uint64_t seed : {100, 101, 102})
    ExpectTheIssuesTolerances(Calibrate("experiments/sim/paper_color_charuco.yaml", seed));
}

// An aprilgrid (Kalibr's layout, 6 x 6 tags of 10 cm, libapriltag's corners): the issue's
// tolerances, as with the chessboard: camera 100 fx, fy within 0.03 %, cx, cy within 0.5 px,
// the extrinsic 0.16 deg / 9.1 mm (along the capture's weakest translation: close to the
// 10 mm).
TEST(SimulatedColorCamera, AprilgridCalibratesAnUnknownCamera) {
  ExpectTheIssuesTolerances(Calibrate("experiments/sim/paper_color_aprilgrid.yaml", 100));
}

TEST(SimulatedColorCamera, SameImageOnOneOrTwoThreadsAndTheGroundTruthComposes) {
  const DrawnCamera drawn = DrawCamera(5);
  const std::string one =
      SimulateWith("color_threads1", "experiments/sim/paper_color_chessboard.yaml", drawn,
                   "poses: 2\nthreads: 1\n");
  const std::string two =
      SimulateWith("color_threads2", "experiments/sim/paper_color_chessboard.yaml", drawn,
                   "poses: 2\nthreads: 2\n");
  for (const char* file : {"color/000.png", "color/001.png", "target.yaml"})
    EXPECT_EQ(testing::Slurp(one + "/" + file), testing::Slurp(two + "/" + file)) << file;
  const Dataset dataset = ReadDataset(one);
  const DatasetStream* color = dataset.Find(StreamKind::kColor);
  ASSERT_NE(color, nullptr);
  EXPECT_NEAR(color->camera.fx, drawn.camera.fx, 1e-9);
  const RigidTransform truth = *dataset.CameraFromLaser();
  const RigidTransform expected_t = drawn.camera_from_depth;
  const Eigen::Vector3d p(0.3, -0.2, 0.0);  // a laser point
  EXPECT_LT((truth * p - expected_t * (*dataset.depth_from_laser * p)).norm(), 1e-12);
  const ColorImage image = ReadColorPng(one + "/color/000.png");
  EXPECT_EQ(image.width, 640);
}

}  // namespace
}  // namespace lkcalib::sim
