#include "lkcalib/experiment/sweep.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "lkcalib/calib/cramer_rao_bound.h"
#include "lkcalib/common/error.h"
#include "lkcalib/experiment/sweep_store.h"
#include "lkcalib/experiment/trial.h"
#include "lkcalib/io/dataset.h"
#include "lkcalib/io/yaml_fields.h"
#include "sim/simulator.h"
#include "testing/errors.h"
#include "testing/files.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;
const std::string kSource = LKCALIB_SOURCE_DIR;

fs::path TempFolder(const std::string& name) {
  return testing::FreshFolder("lkcalib_sweep_test_" + name);
}

TEST(Sweep, InMemoryExtractionGivesTheFilePipelinesCorrespondencesBitForBit) {
  YAML::Node tree = LoadYamlWithBase(kSource + "/experiments/sim/paper_chessboard.yaml");
  tree["poses"] = 4;
  const sim::SimulationConfig config = sim::ParseSimulationConfig(tree, "test");
  ExtractionOptions options;
  options.plane.max_iterations = 300;
  const fs::path folder = TempFolder("files");
  sim::Simulate(config, folder.string());
  const ExtractionResult from_files = ExtractDataset(ReadDataset(folder.string()), options);
  const ExtractionResult in_memory = ExtractSimulatedCapture(config, options);
  const auto& a = from_files.correspondences.poses;
  const auto& b = in_memory.correspondences.poses;
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(a.size(), 3u);
  for (size_t j = 0; j < a.size(); ++j) {
    EXPECT_EQ(a[j].id, b[j].id);
    EXPECT_EQ(a[j].plane_in_camera.normal, b[j].plane_in_camera.normal);  // exact, not near
    EXPECT_EQ(a[j].plane_in_camera.distance, b[j].plane_in_camera.distance);
    ASSERT_EQ(a[j].points_in_laser.size(), b[j].points_in_laser.size());
    for (size_t i = 0; i < a[j].points_in_laser.size(); ++i)
      ASSERT_EQ(a[j].points_in_laser[i], b[j].points_in_laser[i]) << "pose " << j << " point " << i;
  }
}

TEST(Sweep, FisherInformationOfKnownPlanesMatchesFiniteDifferencesOfTheRanges) {
  SyntheticOptions options;
  options.num_poses = 6;
  options.points_per_pose = 10;
  const SyntheticScene scene = GenerateSyntheticCorrespondences(options);
  const RigidTransform& truth = scene.depth_from_laser;
  const std::vector<double> sigmas(CountPoints(scene.observations), 0.01);
  const Eigen::Matrix<double, 6, 6> information =
      FisherInformation(scene.observations, scene.true_planes, truth, sigmas, {});
  // The true range of each point's ray as the extrinsic moves: J^T J / sigma^2 by hand.
  auto ranges = [&](const Eigen::Matrix<double, 6, 1>& xi) {
    RigidTransform moved = truth;
    const double angle = xi.head<3>().norm();
    if (angle > 0)
      moved.rotation =
          Eigen::AngleAxisd(angle, xi.head<3>() / angle).toRotationMatrix() * truth.rotation;
    moved.translation += xi.tail<3>();
    std::vector<double> r;
    for (size_t j = 0; j < scene.observations.size(); ++j) {
      const Plane& plane = scene.true_planes[j];
      for (const Eigen::Vector2d& p : scene.observations[j].points_in_laser) {
        const Eigen::Vector3d u = Eigen::Vector3d(p.x(), p.y(), 0).normalized();
        r.push_back((plane.distance - plane.normal.dot(moved.translation)) /
                    plane.normal.dot(moved.rotation * u));
      }
    }
    return r;
  };
  Eigen::MatrixXd jacobian(sigmas.size(), 6);
  const double h = 1e-7;
  for (int k = 0; k < 6; ++k) {
    Eigen::Matrix<double, 6, 1> plus = Eigen::Matrix<double, 6, 1>::Zero(), minus = plus;
    plus(k) = h;
    minus(k) = -h;
    const std::vector<double> a = ranges(plus), b = ranges(minus);
    for (size_t i = 0; i < a.size(); ++i) jacobian(i, k) = (a[i] - b[i]) / (2 * h);
  }
  const Eigen::MatrixXd expected = jacobian.transpose() * jacobian / (0.01 * 0.01);
  EXPECT_LT((information - expected).norm(), 1e-5 * expected.norm());
  double rotation = 0, translation = 0;
  EXPECT_TRUE(CramerRaoTraces(information, &rotation, &translation));
  EXPECT_GT(rotation, 0);
  EXPECT_GT(translation, 0);
}

TEST(Sweep, TrialSeedsDependOnSettingAndTrialOnly) {
  // Pinned: splitmix64 of (config seed, setting, trial), written out independently (Python,
  // the constants of Steele et al.'s splitmix64). A change here moves every committed sweep.
  EXPECT_EQ(TrialSeed(1, 2, 3), 1748607912u);
  EXPECT_EQ(TrialSeed(2014, 0, 0), 359553500u);
  EXPECT_EQ(TrialSeed(7, 100, 100000), 1464070360u);
  EXPECT_NE(TrialSeed(1, 2, 3), TrialSeed(1, 3, 2));  // setting and trial do not commute
  EXPECT_NE(TrialSeed(1, 2, 3), TrialSeed(2, 2, 3));
  // Every trial of a 50 x 200 sweep has its own stream, each fitting the configs' 31 bits.
  std::set<std::uint64_t> seeds;
  for (int setting = 0; setting < 50; ++setting) {
    for (int trial = 0; trial < 200; ++trial) {
      const std::uint64_t seed = TrialSeed(2014, setting, trial);
      EXPECT_LT(seed, 1ull << 31);
      seeds.insert(seed);
    }
  }
  EXPECT_EQ(seeds.size(), 10000u);
}

std::string WriteConfig(const fs::path& folder, const std::string& text) {
  const fs::path path = folder / "sweep.yaml";
  std::ofstream(path) << text;
  return path.string();
}

std::string ErrorOf(const std::string& path) {
  return testing::InputErrorOf([&] { ReadSweepConfig(path); });
}

TEST(Sweep, BadConfigsNameTheFileAndTheField) {
  const fs::path folder = TempFolder("bad");
  const std::string head = "format: lkcalib-sweep/1\nbase:\n  generate: {poses: 8}\n";
  EXPECT_NE(ErrorOf(WriteConfig(folder, head + "factors:\n  - {key: range_nois, values: [1]}\n"
                                               "trials: 2\nseed: 1\n"))
                .find("factors[0]"),
            std::string::npos);
  EXPECT_NE(ErrorOf(WriteConfig(folder, head + "factors:\n  - {key: poses, values: [8]}\n"
                                               "seed: 1\n"))
                .find("trials"),
            std::string::npos);
  EXPECT_NE(ErrorOf(WriteConfig(folder, head + "factors:\n  - {key: poses, values: [2]}\n"
                                               "trials: 2\nseed: 1\n"))
                .find("setting 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf(WriteConfig(folder, head + "factors:\n  - {scale: poses, values: [x]}\n"
                                               "trials: 2\nseed: 1\n"))
                .find("sweep.yaml"),
            std::string::npos);
  // Each key of the field tables, checked where it is read.
  const std::string factors = "factors:\n  - {key: poses, values: [8]}\n";
  EXPECT_NE(ErrorOf(WriteConfig(folder, head + factors + "trials: 0\nseed: 1\n"))
                .find("sweep.yaml: trials: expected 1..1000000, got 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf(WriteConfig(folder, head + factors + "trials: 2\nseed: -3\n"))
                .find("sweep.yaml: seed: expected 0..2147483647, got -3"),
            std::string::npos);
  EXPECT_NE(ErrorOf(WriteConfig(folder, "format: lkcalib-sweep/1\nbase:\n  generate: {poses: 2}\n" +
                                            factors + "trials: 2\nseed: 1\n"))
                .find("poses: expected 3..1000, got 2"),
            std::string::npos);
  EXPECT_NE(ErrorOf(WriteConfig(folder, "format: lkcalib-sweep/1\nbase:\n  generate: {pose: 8}\n" +
                                            factors + "trials: 2\nseed: 1\n"))
                .find("base.generate.pose: unknown key"),
            std::string::npos);
}

TEST(Sweep, ResumingWithAnotherConfigIsRefusedAndTheStoreKept) {
  const fs::path folder = TempFolder("resume");
  const std::string head =
      "format: lkcalib-sweep/1\nbase:\n  generate: {poses: 8, points: 20}\n"
      "factors:\n  - {key: range_noise, values: [0.005]}\nmethods: [linear]\n"
      "seed: 1\n";
  const std::string config = WriteConfig(folder, head + "trials: 3\n");
  RunSweep(config, (folder / "out").string(), SweepOptions());
  const std::string other = WriteConfig(folder, head + "trials: 4\n");
  SweepOptions resume;
  resume.resume = true;
  try {
    RunSweep(other, (folder / "out").string(), resume);
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("another config"), std::string::npos) << error.what();
  }
  std::ifstream trials(folder / "out" / "trials.csv");
  std::stringstream text;
  text << trials.rdbuf();
  const std::string csv = text.str();
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);  // header + 3 trials
}

// A store written by an older lkcalib (another table layout) is refused by name on
// --resume and by sweep-merge, never half-read.
// The store keeps each method's extra-parameter errors by name and gives them back in the
// order written, and none to a method that had none.
TEST(Sweep, TheStoreKeepsEachMethodsExtraErrorsByName) {
  const testing::TempFolder folder("sweep_store_extras");
  SqliteDatabase db((folder.path() / "trials.sqlite").string());
  CreateSweepSchema(&db);
  StoredTrial trial;
  trial.setting = 2;
  trial.trial = 5;
  trial.methods.resize(2);
  trial.methods[0].method = "rt";
  trial.methods[1].method = "rt-depth";
  trial.methods[1].extra_errors = {{"scale", -0.00125}, {"disparity_offset_px", 0.0625}};
  InsertTrial(&db, trial);
  const std::vector<StoredTrial> read = ReadTrials(&db);
  ASSERT_EQ(read.size(), 1u);
  ASSERT_EQ(read[0].methods.size(), 2u);
  EXPECT_TRUE(read[0].methods[0].extra_errors.empty());
  EXPECT_EQ(read[0].methods[1].extra_errors, trial.methods[1].extra_errors);
}

TEST(Sweep, AStoreOfAnOlderLayoutIsRefused) {
  const fs::path folder = TempFolder("old_store");
  const std::string config =
      WriteConfig(folder,
                  "format: lkcalib-sweep/1\nbase:\n  generate: {poses: 8, points: 20}\n"
                  "factors:\n  - {key: range_noise, values: [0.005]}\nmethods: [linear]\nseed: 1\n"
                  "trials: 2\n");
  RunSweep(config, (folder / "out").string(), SweepOptions());
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((folder / "out" / "trials.sqlite").c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "UPDATE meta SET value = 'lkcalib-sweep-store/1' WHERE key = 'format'",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  SweepOptions resume;
  resume.resume = true;
  for (int merge = 0; merge < 2; ++merge) {
    try {
      if (merge) {
        MergeSweeps({(folder / "out").string()}, (folder / "merged").string());
      } else {
        RunSweep(config, (folder / "out").string(), resume);
      }
      FAIL() << "expected an InputError";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what())
                    .find(std::string("trials.sqlite: format: expected ") + kSweepStoreFormat +
                          ", got lkcalib-sweep-store/1"),
                std::string::npos)
          << error.what();
    }
  }
}

}  // namespace
}  // namespace lkcalib
