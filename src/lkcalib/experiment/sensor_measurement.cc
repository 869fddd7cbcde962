#include "lkcalib/experiment/sensor_measurement.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/eval/summary.h"
#include "lkcalib/experiment/config.h"
#include "lkcalib/io/csv.h"
#include "sim/kinect_model.h"
#include "sim/laser_model.h"
#include "sim/pose_sampler.h"
#include "sim/scene.h"
#include "sim/targets.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

constexpr char kKhoshelham[] =
    "Khoshelham & Oude Elberink 2012: sigma_z = 1.425e-3 z^2 (docs/sensors.md)";
constexpr char kNguyen[] =
    "Nguyen, Izadi & Lovell 2012: sigma_z = 0.0012 + 0.0019 (z - 0.4)^2, 10-60 deg "
    "(docs/sensors.md)";
constexpr char kLaserSigmaDatasheet[] =
    "URG-04LX datasheet +-10 mm to 1 m / +-1 % beyond, read as 2 sigma (not checked: an "
    "accuracy bound, the bias in it)";
constexpr char kCrenel[] =
    "Devaux et al. 2014 Figure 4: 5.76 cm crenels (distance and incidence of that pose not "
    "given; 2 m and 30 deg assumed, uncertain)";
constexpr char kDropout[] =
    "Devaux et al. 2014 Section 3: returns drop out from about 30 deg of incidence";

double KhoshelhamSigma(double z) { return 1.425e-3 * z * z; }
double NguyenSigma(double z) { return 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4); }

// 1.4826 x the median absolute deviation about the median: sigma for Gaussian samples.
double RobustSigma(const std::vector<double>& values) {
  const double centre = Median(values);
  std::vector<double> deviations(values.size());
  for (size_t i = 0; i < values.size(); ++i) deviations[i] = std::abs(values[i] - centre);
  return 1.4826 * Median(deviations);
}

double StandardDeviation(const std::vector<double>& values) {
  if (values.size() < 2) return 0.0;
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double sum = 0.0;
  for (double v : values) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / static_cast<double>(values.size() - 1));
}

}  // namespace

namespace {

// ---------------------------------------------------------------------------- Kinect

// A 20 x 20 m plane through (0, 0, z) of the depth frame, turned by `incidence` about the
// camera's vertical axis (normal (-sin, 0, cos) before facing the camera).
struct TiltedPlane {
  Eigen::Vector3d normal;
  double offset = 0.0;  // normal . p = offset
};

TiltedPlane AddTiltedPlane(double z, double incidence, sim::Scene* scene) {
  const Eigen::Vector3d along(std::cos(incidence), 0.0, std::sin(incidence));
  const Eigen::Vector3d down(0.0, 1.0, 0.0);
  const Eigen::Vector3d normal = along.cross(down);
  sim::Rectangle plane;
  plane.world_from_surface.rotation.col(0) = along;
  plane.world_from_surface.rotation.col(1) = down;
  plane.world_from_surface.rotation.col(2) = normal;
  plane.world_from_surface.translation = Eigen::Vector3d(0, 0, z) - 10.0 * along - 10.0 * down;
  plane.width = 20.0;
  plane.height = 20.0;
  plane.uniform_albedo = 0.5;
  plane.is_target = true;
  scene->AddRectangle(plane);
  scene->Commit();
  return {normal, normal.z() * z};
}

// Depth errors of the valid pixels of `frame` where `use` holds, about the plane
// normal . p = offset of the depth frame, each divided by `sigma` of the true depth.
template <typename Use, typename Sigma>
std::vector<double> NormalisedErrors(const sim::DepthFrame& frame,
                                     const sim::DepthCameraConfig& camera,
                                     const Eigen::Vector3d& normal, double offset, const Use& use,
                                     const Sigma& sigma, std::vector<double>* true_depths) {
  std::vector<double> errors;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const size_t i = static_cast<size_t>(v) * frame.width + u;
      if (!frame.depth_mm[i] || !use(u, v, i)) continue;
      // The pixel's ray through the nominal pinhole: the driver's back-projection.
      const Eigen::Vector3d ray((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1.0);
      const double along = normal.dot(ray);
      if (std::abs(along) < 1e-9) continue;
      const double z_true = offset / along;
      if (!(z_true > 0)) continue;
      errors.push_back((frame.depth_mm[i] * 1e-3 - z_true) / sigma(z_true));
      if (true_depths) true_depths->push_back(z_true);
    }
  }
  return errors;
}

std::string Metres(double z) { return Fixed(z, 2) + " m"; }

}  // namespace

void MeasureDepthScenes(const SensorReportConfig& config, const SensorReportModel& model,
                        const sim::DepthCameraConfig& camera, FidelityRows* rows,
                        std::ostringstream* curves) {
  std::uint64_t stream = 0;
  for (double incidence_deg : config.depth_incidences_deg) {
    for (double z : config.depth_distances) {
      sim::Scene scene;
      const TiltedPlane plane = AddTiltedPlane(z, incidence_deg * kDegree, &scene);
      const sim::DepthFrame frame =
          sim::RenderDepthFrame(scene, RigidTransform(), camera, config.seed, ++stream, 1);
      const int w = config.window_px;
      auto in_window = [&](int u, int v, size_t) {
        return std::abs(u - camera.cx) <= w && std::abs(v - camera.cy) <= w;
      };
      std::vector<double> depths;
      const std::vector<double> k = NormalisedErrors(frame, camera, plane.normal, plane.offset,
                                                     in_window, KhoshelhamSigma, &depths);
      const std::vector<double> n = NormalisedErrors(frame, camera, plane.normal, plane.offset,
                                                     in_window, NguyenSigma, nullptr);
      if (k.size() < 100) continue;  // out of the camera's range
      // A wall faced by hand (a few degrees off) spans less than a disparity level or two
      // in the window, so 1.4826 MAD sees mostly which of two levels wins: the standard
      // deviation is the statistic there (Khoshelham's too). Exactly facing, one disparity
      // covers the wall and the error is that of its phase between two levels.
      const bool wall = incidence_deg < 10.0;
      const double ratio = wall ? StandardDeviation(k) : RobustSigma(k);
      const double ratio_nguyen = wall ? StandardDeviation(n) : RobustSigma(n);
      const double z_median = Median(depths);
      const std::string scene_name =
          (wall ? "wall " : "plane ") + Fixed(incidence_deg, incidence_deg < 10 ? 1 : 0) + " deg";
      const std::string condition =
          scene_name + ", z " + Metres(z) + (wall ? " (std)" : " (1.4826 MAD)");
      // The exactly facing wall is reported, not checked: its error is the phase of one
      // disparity between two levels (and at 1 m the millimetre rounding of +-1.4 mm).
      rows->Add(model.name, model.checked,
                incidence_deg == 0.0 ? "depth_sigma_facing" : "depth_sigma", condition,
                ratio * KhoshelhamSigma(z_median), KhoshelhamSigma(z_median), kKhoshelham);
      if (incidence_deg >= 10.0 && incidence_deg <= 60.0) {
        rows->Add(model.name, model.checked, "depth_sigma_nguyen", condition,
                  ratio_nguyen * NguyenSigma(z_median), NguyenSigma(z_median), kNguyen);
      }
      *curves << model.name << "," << scene_name << "," << Fixed(incidence_deg, 1) << ","
              << Fixed(z_median, 4) << "," << Fixed(ratio * KhoshelhamSigma(z_median), 6) << ","
              << Fixed(KhoshelhamSigma(z_median), 6) << "," << Fixed(NguyenSigma(z_median), 6)
              << "\n";
    }
  }
}

// The paper's captures pose by pose, the frames exactly as `lkcalib simulate` renders them.
void MeasureCaptures(const SensorReportConfig& config, const SensorReportModel& model,
                     FidelityRows* rows, std::ostringstream* curves) {
  for (const std::string& path : config.captures) {
    const sim::SimulationConfig capture =
        sim::ParseSimulationConfig(MergeYaml(LoadYamlWithBase(path), model.overlay), path);
    const RigidTransform& depth_from_laser = capture.rig.depth_from_laser;
    const RigidTransform world_from_depth = depth_from_laser.Inverse();
    const std::vector<RigidTransform> targets =
        sim::SampleTargetPoses(capture.poses, capture.sampler, capture.target, capture.rig,
                               capture.depth_camera, capture.seed);
    const sim::DepthCameraConfig& camera = capture.depth_camera;
    for (int j = 0; j < capture.poses; ++j) {
      sim::Scene scene;
      sim::BuildCalibrationScene(capture, targets[j], &scene);
      const sim::DepthFrame frame =
          sim::RenderDepthFrame(scene, world_from_depth, camera, capture.seed,
                                2 * static_cast<std::uint64_t>(j) + 1, capture.threads);
      const Eigen::Vector3d normal = depth_from_laser.rotation * targets[j].rotation.col(2);
      const double offset = normal.dot(depth_from_laser * targets[j].translation);
      // The target mask eroded by erosion_px (a square neighbourhood): no edge pixels.
      const int r = config.erosion_px;
      auto interior = [&](int u, int v, size_t) {
        for (int dv = -r; dv <= r; ++dv) {
          for (int du = -r; du <= r; ++du) {
            const int uu = u + du, vv = v + dv;
            if (uu < 0 || vv < 0 || uu >= frame.width || vv >= frame.height) return false;
            if (!frame.target_mask[static_cast<size_t>(vv) * frame.width + uu]) return false;
          }
        }
        return true;
      };
      std::vector<double> depths;
      const std::vector<double> k =
          NormalisedErrors(frame, camera, normal, offset, interior, KhoshelhamSigma, &depths);
      if (k.size() < 100) continue;
      const double ratio = RobustSigma(k);
      const double z_median = Median(depths);
      const std::string name = fs::path(path).stem().string();
      rows->Add(model.name, model.checked, "depth_sigma_capture",
                name + " pose " + std::to_string(j) + ", z " + Metres(z_median) + " (1.4826 MAD)",
                ratio * KhoshelhamSigma(z_median), KhoshelhamSigma(z_median), kKhoshelham);
      *curves << model.name << "," << name << ",capture," << Fixed(z_median, 4) << ","
              << Fixed(ratio * KhoshelhamSigma(z_median), 6) << ","
              << Fixed(KhoshelhamSigma(z_median), 6) << "," << Fixed(NguyenSigma(z_median), 6)
              << "\n";
    }
  }
}

namespace {

// ---------------------------------------------------------------------------- laser

// A board of the capture's target (or a uniform white wall) standing on the scan plane at
// `range` ahead of the laser, turned by `incidence` about the vertical; the laser is the
// world frame (x forward, z up).
struct Board {
  Eigen::Vector3d corner, along;
  double width = 0.0;
};

Board AddBoard(const sim::TargetConfig& target, bool white_wall, double range, double incidence,
               sim::Scene* scene) {
  sim::Rectangle board;
  const Eigen::Vector3d along(std::sin(incidence), std::cos(incidence), 0.0);
  const Eigen::Vector3d up(0.0, 0.0, 1.0);
  board.world_from_surface.rotation.col(0) = along;
  board.world_from_surface.rotation.col(1) = up;
  board.world_from_surface.rotation.col(2) = along.cross(up);
  board.width = white_wall ? 4.0 : target.width;
  board.height = white_wall ? 2.0 : target.height;
  board.world_from_surface.translation =
      Eigen::Vector3d(range, 0, 0) - 0.5 * board.width * along - 0.5 * board.height * up;
  if (white_wall) {
    board.uniform_albedo = target.albedo_white;
  } else {
    board.albedo = sim::MakeTargetAlbedo(target);
  }
  board.is_target = true;
  scene->AddRectangle(board);
  scene->Commit();
  return {board.world_from_surface.translation, along, board.width};
}

// The exact hits of every beam, and whether the beam is well inside the board (3 cm
// from its edges, so that mixed pixels at the edges stay out).
struct ExactBeams {
  std::vector<sim::Hit> hits;
  std::vector<char> inside;
};

ExactBeams CastExact(const sim::Scene& scene, const sim::LaserConfig& laser, const Board& board) {
  ExactBeams beams;
  for (int b = 0; b < laser.beams; ++b) {
    const double angle = laser.angle_min + b * laser.angle_increment;
    const sim::Hit hit = scene.Intersect(
        Eigen::Vector3d::Zero(), Eigen::Vector3d(std::cos(angle), std::sin(angle), 0), 0, 1e3);
    const double s = board.along.dot(hit.point - board.corner);
    beams.inside.push_back(hit.valid && hit.on_target && s > 0.03 && s < board.width - 0.03);
    beams.hits.push_back(hit);
  }
  return beams;
}

struct LaserSigmaInterval {
  double from = 0, to = 0, sigma = 0;
  int beams = 0;
};

// A `lkcalib laser-noise` ranges.csv, its columns by name (sensor/laser_noise.h).
std::vector<LaserSigmaInterval> ReadLaserSigmaAnchor(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the laser's sigma anchor (laser.sigma_anchor)");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = SplitCsvLine(line);
  auto column = [&](const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    if (at == header.end()) throw InputError(path + ": header: expected a column " + name);
    return static_cast<size_t>(at - header.begin());
  };
  const size_t from = column("from_m"), to = column("to_m"), beams = column("beams"),
               sigma = column("sigma_m");
  std::vector<LaserSigmaInterval> intervals;
  ForEachCsvRow(in, [&](const std::vector<std::string>& fields, int number) {
    const std::string where = path + ": line " + std::to_string(number) + ": ";
    if (fields.size() != header.size())
      throw InputError(where + "expected " + std::to_string(header.size()) + " fields");
    auto value = [&](size_t k) { return *ParseCsvNumber(fields[k], where, header[k], false); };
    intervals.push_back({value(from), value(to), value(sigma), static_cast<int>(value(beams))});
  });
  return intervals;
}

}  // namespace

void MeasureLaser(const SensorReportConfig& config, const sim::SimulationConfig& base,
                  FidelityRows* rows, std::ostringstream* sigma_curve,
                  std::ostringstream* crenel_curve, std::ostringstream* dropout_curve) {
  const sim::LaserConfig& laser = base.laser;
  std::uint64_t stream = 1000000;
  // Random error: a white wall at normal incidence, the beams within 10 deg of the front.
  auto sigma_at = [&](double range) {
    sim::Scene scene;
    const Board wall = AddBoard(base.target, true, range, 0.0, &scene);
    const ExactBeams exact = CastExact(scene, laser, wall);
    std::vector<std::vector<double>> readings(laser.beams);
    for (int k = 0; k < config.scans; ++k) {
      const sim::LaserScan scan =
          sim::SimulateScan(scene, RigidTransform(), laser, config.seed, ++stream);
      for (int b = 0; b < laser.beams; ++b) {
        const double angle = laser.angle_min + b * laser.angle_increment;
        if (exact.inside[b] && std::abs(angle) < 10 * kDegree && scan.valid[b])
          readings[b].push_back(scan.ranges[b]);
      }
    }
    double variance = 0.0;
    int used = 0;
    for (const std::vector<double>& r : readings) {
      if (r.size() < 10) continue;
      const double sd = StandardDeviation(r);
      variance += sd * sd;
      ++used;
    }
    return used == 0 ? -1.0 : std::sqrt(variance / used);
  };
  // Checked against the real recording, at each measured interval's middle.
  for (const LaserSigmaInterval& interval : ReadLaserSigmaAnchor(config.sigma_anchor)) {
    if (interval.from < config.sigma_anchor_from - 1e-9 ||
        interval.to > config.sigma_anchor_to + 1e-9 || interval.beams == 0)
      continue;
    const double range = 0.5 * (interval.from + interval.to);
    const double sigma = sigma_at(range);
    if (sigma < 0) continue;
    rows->Add("laser", true, "laser_range_sigma",
              "white wall, range " + Metres(range) + " (real: " + Metres(interval.from) + "-" +
                  Metres(interval.to) + ", " + std::to_string(interval.beams) + " beams)",
              sigma, interval.sigma, config.sigma_anchor_source);
  }
  // Beside the datasheet's accuracy, read as 2 sigma, for comparison (not checked).
  for (double range : config.laser_ranges) {
    const double sigma = sigma_at(range);
    if (sigma < 0) continue;
    const double bound = range <= 1.0 ? 0.010 : 0.01 * range;  // the datasheet's accuracy
    rows->Add("laser", false, "laser_range_sigma_datasheet", "white wall, range " + Metres(range),
              sigma, 0.5 * bound, kLaserSigmaDatasheet);
    *sigma_curve << Fixed(range, 3) << "," << Fixed(sigma, 6) << "," << Fixed(0.5 * bound, 6)
                 << "\n";
  }
  // Crenels: median range error on black minus on white, along the chessboard's segment.
  const double mid_albedo = 0.5 * (laser.albedo_black + laser.albedo_white);
  for (double range : config.crenel_ranges) {
    for (double incidence_deg : config.crenel_incidences_deg) {
      sim::Scene scene;
      const Board board = AddBoard(base.target, false, range, incidence_deg * kDegree, &scene);
      const ExactBeams exact = CastExact(scene, laser, board);
      std::vector<double> black, white;
      for (int k = 0; k < config.scans; ++k) {
        const sim::LaserScan scan =
            sim::SimulateScan(scene, RigidTransform(), laser, config.seed, ++stream);
        for (int b = 0; b < laser.beams; ++b) {
          if (!exact.inside[b] || !scan.valid[b]) continue;
          const double error = scan.ranges[b] - exact.hits[b].distance;
          (exact.hits[b].albedo < mid_albedo ? black : white).push_back(error);
        }
      }
      if (black.size() < 10 || white.size() < 10) continue;
      const double amplitude = Median(black) - Median(white);
      *crenel_curve << Fixed(range, 3) << "," << Fixed(incidence_deg, 1) << ","
                    << Fixed(amplitude, 6) << "\n";
      if (range == config.crenel_anchor_range &&
          incidence_deg == config.crenel_anchor_incidence_deg) {
        rows->Add("laser", true, "crenel_amplitude",
                  "chessboard, range " + Metres(range) + ", " + Fixed(incidence_deg, 0) + " deg",
                  amplitude, config.crenel_anchor_amplitude, kCrenel);
      }
    }
  }
  // Dropouts: the fraction of the returns along the chessboard's segment that are lost.
  double previous_deg = 0.0, previous_rate = 0.0, onset = -1.0;
  bool first = true;
  for (double incidence_deg : config.dropout_incidences_deg) {
    sim::Scene scene;
    const Board board =
        AddBoard(base.target, false, config.dropout_range, incidence_deg * kDegree, &scene);
    const ExactBeams exact = CastExact(scene, laser, board);
    long on_board = 0, lost = 0, dark = 0, dark_lost = 0;
    for (int k = 0; k < config.scans; ++k) {
      const sim::LaserScan scan =
          sim::SimulateScan(scene, RigidTransform(), laser, config.seed, ++stream);
      for (int b = 0; b < laser.beams; ++b) {
        if (!exact.inside[b]) continue;
        const bool is_dark = exact.hits[b].albedo < mid_albedo;
        ++on_board;
        dark += is_dark;
        if (!scan.valid[b]) {
          ++lost;
          dark_lost += is_dark;
        }
      }
    }
    if (on_board == 0) continue;
    const double rate = static_cast<double>(lost) / static_cast<double>(on_board);
    const double dark_rate =
        dark ? static_cast<double>(dark_lost) / static_cast<double>(dark) : 0.0;
    *dropout_curve << Fixed(incidence_deg, 1) << "," << Fixed(rate, 6) << "," << Fixed(dark_rate, 6)
                   << "\n";
    if (onset < 0 && rate >= config.dropout_onset_fraction) {
      // Linear between the grid's incidences on either side of the threshold.
      onset = first ? incidence_deg
                    : previous_deg + (config.dropout_onset_fraction - previous_rate) /
                                         (rate - previous_rate) * (incidence_deg - previous_deg);
    }
    previous_deg = incidence_deg;
    previous_rate = rate;
    first = false;
  }
  rows->Add("laser", true, "dropout_onset_deg",
            "chessboard, range " + Metres(config.dropout_range) + ", " +
                Fixed(100 * config.dropout_onset_fraction, 0) + " % of the segment lost",
            onset < 0 ? 0.0 : onset, config.dropout_anchor_deg, kDropout);
}

}  // namespace lkcalib
