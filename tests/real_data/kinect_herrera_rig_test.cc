// camera_from_depth and the depth unit of a real Kinect v1 against its colour camera, without a
// laser (pipeline/calibrate_planes_rig.h), on Herrera et al.'s toolbox data
// (../shared/data/real/kinect_herrera): the depth planes extracted here inside the toolbox's
// polygons through its unit, the colour planes those scripts/kinect_herrera committed
// (results/real/kinect_herrera/color_planes.yaml: the board's pose in the 38 1280 x 1024 frames
// takes a minute in Release, ten under the sanitizers). camera_from_depth within 0.6 deg and
// 10 mm of both the toolbox's results, the corrected unit's depth within 0.5 % of the toolbox's
// over the boards' depths (the bars). Skips when the shared folder is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "lkcalib/import/kinect_toolbox_import.h"
#include "lkcalib/io/correspondences.h"
#include "lkcalib/io/depth_unit_file.h"
#include "lkcalib/pipeline/calibrate_planes_rig.h"
#include "lkcalib/pipeline/extract_dataset.h"
#include "testing/files.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

TEST(KinectHerreraRig, CameraFromDepthAndTheUnitAgainstTheColourCamera) {
  const fs::path data =
      fs::path(LKCALIB_SOURCE_DIR) / ".." / "shared" / "data" / "real" / "kinect_herrera";
  if (!fs::exists(data / "0000-d.pgm")) GTEST_SKIP() << data << " is absent";
  testing::TempFolder folder;
  const std::string full_set = (data / "full_set.yml").string();
  KinectToolboxImportOptions import;
  import.folder = data.string();
  import.depth_unit = ReadDepthUnit(full_set);
  import.polygons = (data / "toolbox_depth_polygons.yaml").string();
  ImportKinectToolbox(import, folder.Path("dataset"));
  const ExtractionResult depth = ExtractDataset(ReadDataset(folder.Path("dataset")), {});
  const std::string color_file =
      std::string(LKCALIB_SOURCE_DIR) + "/results/real/kinect_herrera/color_planes.yaml";
  const CorrespondenceSet color = ReadCorrespondences(color_file, /*planes_only=*/true);

  PlanesRigRequest request;
  request.depth_file = "the polygons' planes";
  request.color_file = color_file;
  request.depth_unit = full_set;
  request.depth_unit_out = folder.Path("unit.yaml");
  std::ostringstream log;
  const PlanesRigSolution solution = CalibratePlanesRig(request, depth.correspondences, color, log);
  std::cout << log.str();
  EXPECT_TRUE(solution.registration.weighted);
  for (const char* name : {"full_set.yml", "small_set.yml"}) {
    const RigidTransform toolbox = *ReadKinectToolboxYaml((data / name).string()).camera_from_depth;
    const RigidTransform& ours = solution.registration.camera_from_depth;
    const double degrees = RotationAngleBetween(ours.rotation, toolbox.rotation) * 180 / M_PI;
    const double mm = 1e3 * (ours.translation - toolbox.translation).norm();
    std::cout << name << ": " << degrees << " deg, " << mm << " mm\n";
    EXPECT_LT(degrees, 0.6) << name;
    EXPECT_LT(mm, 10.0) << name;
  }
  // The unit's depth for the same corrected disparity, over the boards' depths.
  const DepthUnit toolbox = ReadDepthUnit(full_set);
  const DepthUnit ours = ReadDepthUnit(folder.Path("unit.yaml"));
  for (double z = 0.41; z <= 3.41; z += 0.05) {
    const double d = (1.0 / z - toolbox.c0) / toolbox.c1;
    EXPECT_NEAR(1.0 / (ours.c1 * d + ours.c0), z, 0.005 * z) << z;
  }
}

}  // namespace
}  // namespace lkcalib
