#include "lkcalib/experiment/sensor_report.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/eval/summary.h"
#include "lkcalib/experiment/config.h"
#include "lkcalib/experiment/provenance.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/yaml_fields.h"
#include "sim/kinect_model.h"
#include "sim/laser_model.h"
#include "sim/pose_sampler.h"
#include "sim/scene.h"
#include "sim/simulator.h"
#include "sim/targets.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

constexpr char kKhoshelham[] =
    "Khoshelham & Oude Elberink 2012: sigma_z = 1.425e-3 z^2 (anchors.md)";
constexpr char kNguyen[] =
    "Nguyen, Izadi & Lovell 2012: sigma_z = 0.0012 + 0.0019 (z - 0.4)^2, 10-60 deg (anchors.md)";
constexpr char kLaserSigma[] =
    "URG-04LX datasheet +-10 mm to 1 m / +-1 % beyond, read as 2 sigma (uncertain: Kneip et "
    "al. 2009 and Okubo et al. 2009 measured it; their tables were not reachable)";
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

// ---------------------------------------------------------------------------- config

struct ModelSpec {
  std::string name;
  bool checked = true;
  YAML::Node overlay;  // merged over every sim config of the report
};

struct ReportConfig {
  std::string path;
  std::string simulate;  // the sim config whose sensors are tested
  std::uint64_t seed = 1;
  std::vector<ModelSpec> models;
  std::vector<double> depth_distances, depth_incidences_deg;
  int window_px = 60;
  std::vector<std::string> captures;
  int erosion_px = 4;
  std::vector<double> laser_ranges;
  int scans = 200;
  std::vector<double> crenel_ranges, crenel_incidences_deg;
  double crenel_anchor_range = 2.0, crenel_anchor_incidence_deg = 30.0;
  double crenel_anchor_amplitude = 0.0576;
  double dropout_range = 2.0;
  std::vector<double> dropout_incidences_deg;
  double dropout_onset_fraction = 0.05;
  double dropout_anchor_deg = 30.0;
  std::map<std::string, double> tolerances;
};

std::vector<double> PositiveList(const YamlContext& context, const YAML::Node& map,
                                 const std::string& section, const std::string& key, double minimum,
                                 double maximum) {
  const std::string field = section + "." + key;
  std::vector<double> values = context.FiniteVector(context.Require(map, section, key), field, -1);
  if (values.empty()) context.Fail(field, "a non-empty list of numbers");
  for (double v : values) {
    if (v < minimum || v > maximum) {
      context.Fail(field, "values in [" + Fixed(minimum, 2) + ", " + Fixed(maximum, 2) + "], got " +
                              RoundTrip(v));
    }
  }
  return values;
}

ReportConfig ReadReportConfig(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  const YamlContext context(path, "");
  RequireKnownKeys(
      root, context, "",
      {"format", "simulate", "seed", "models", "depth", "captures", "laser", "tolerances"});
  const std::string format = context.String(context.Require(root, "", "format"), "format");
  if (format != "lkcalib-sensors/1")
    context.Fail("format", "expected 'lkcalib-sensors/1', got '" + format + "'");
  ReportConfig config;
  config.path = path;
  config.simulate =
      ResolveConfigPath(path, context.String(context.Require(root, "", "simulate"), "simulate"));
  const int seed = context.Integer(context.Require(root, "", "seed"), "seed");
  if (seed < 0) context.Fail("seed", "expected >= 0");
  config.seed = static_cast<std::uint64_t>(seed);

  const YAML::Node models = context.Require(root, "", "models");
  if (!models.IsSequence() || models.size() == 0)
    context.Fail("models", "a list of models", models);
  for (size_t i = 0; i < models.size(); ++i) {
    const std::string field = "models[" + std::to_string(i) + "]";
    RequireKnownKeys(models[i], context, field, {"name", "overlay", "checked"});
    ModelSpec model;
    model.name = context.String(context.Require(models[i], field, "name"), field + ".name");
    if (models[i]["checked"])
      model.checked = context.Bool(models[i]["checked"], field + ".checked");
    if (models[i]["overlay"])
      model.overlay = ReadOverlay(models[i]["overlay"], context, path, field + ".overlay");
    config.models.push_back(model);
  }

  const YAML::Node depth = context.Require(root, "", "depth");
  RequireKnownKeys(depth, context, "depth", {"distances", "incidences_deg", "window_px"});
  config.depth_distances = PositiveList(context, depth, "depth", "distances", 0.3, 10.0);
  config.depth_incidences_deg = PositiveList(context, depth, "depth", "incidences_deg", 0.0, 70.0);
  config.window_px =
      context.Integer(context.Require(depth, "depth", "window_px"), "depth.window_px");
  if (config.window_px < 4 || config.window_px > 200)
    context.Fail("depth.window_px", "expected 4..200");

  const YAML::Node captures = context.Require(root, "", "captures");
  RequireKnownKeys(captures, context, "captures", {"configs", "erosion_px"});
  const YAML::Node capture_list = context.Require(captures, "captures", "configs");
  if (!capture_list.IsSequence())
    context.Fail("captures.configs", "a list of sim configs", capture_list);
  for (size_t i = 0; i < capture_list.size(); ++i)
    config.captures.push_back(
        ResolveConfigPath(path, context.String(capture_list[i], "captures.configs")));
  config.erosion_px =
      context.Integer(context.Require(captures, "captures", "erosion_px"), "captures.erosion_px");
  if (config.erosion_px < 0 || config.erosion_px > 50)
    context.Fail("captures.erosion_px", "expected 0..50");

  const YAML::Node laser = context.Require(root, "", "laser");
  RequireKnownKeys(
      laser, context, "laser",
      {"ranges", "scans", "crenel_ranges", "crenel_incidences_deg", "crenel_anchor",
       "dropout_range", "dropout_incidences_deg", "dropout_onset_fraction", "dropout_anchor_deg"});
  config.laser_ranges = PositiveList(context, laser, "laser", "ranges", 0.05, 30.0);
  config.scans = context.Integer(context.Require(laser, "laser", "scans"), "laser.scans");
  if (config.scans < 10 || config.scans > 100000)
    context.Fail("laser.scans", "expected 10..100000");
  config.crenel_ranges = PositiveList(context, laser, "laser", "crenel_ranges", 0.3, 10.0);
  config.crenel_incidences_deg =
      PositiveList(context, laser, "laser", "crenel_incidences_deg", 0.0, 70.0);
  const YAML::Node anchor = context.Require(laser, "laser", "crenel_anchor");
  RequireKnownKeys(anchor, context, "laser.crenel_anchor", {"range", "incidence_deg", "amplitude"});
  config.crenel_anchor_range = context.FiniteDouble(
      context.Require(anchor, "laser.crenel_anchor", "range"), "laser.crenel_anchor.range");
  config.crenel_anchor_incidence_deg =
      context.FiniteDouble(context.Require(anchor, "laser.crenel_anchor", "incidence_deg"),
                           "laser.crenel_anchor.incidence_deg");
  config.crenel_anchor_amplitude = context.FiniteDouble(
      context.Require(anchor, "laser.crenel_anchor", "amplitude"), "laser.crenel_anchor.amplitude");
  if (!(config.crenel_anchor_range > 0.3 && config.crenel_anchor_amplitude > 0 &&
        config.crenel_anchor_incidence_deg >= 0 && config.crenel_anchor_incidence_deg < 70))
    context.Fail("laser.crenel_anchor",
                 "expected range > 0.3 m, amplitude > 0, incidence 0..70 deg");
  config.dropout_range =
      context.FiniteDouble(context.Require(laser, "laser", "dropout_range"), "laser.dropout_range");
  if (!(config.dropout_range > 0.3)) context.Fail("laser.dropout_range", "expected > 0.3 m");
  config.dropout_incidences_deg =
      PositiveList(context, laser, "laser", "dropout_incidences_deg", 0.0, 80.0);
  if (!std::is_sorted(config.dropout_incidences_deg.begin(), config.dropout_incidences_deg.end()))
    context.Fail("laser.dropout_incidences_deg", "expected increasing values");
  config.dropout_onset_fraction = context.FiniteDouble(
      context.Require(laser, "laser", "dropout_onset_fraction"), "laser.dropout_onset_fraction");
  if (!(config.dropout_onset_fraction > 0 && config.dropout_onset_fraction < 1))
    context.Fail("laser.dropout_onset_fraction", "expected a fraction in (0, 1)");
  config.dropout_anchor_deg = context.FiniteDouble(
      context.Require(laser, "laser", "dropout_anchor_deg"), "laser.dropout_anchor_deg");

  const YAML::Node tolerances = context.Require(root, "", "tolerances");
  if (!tolerances.IsMap())
    context.Fail("tolerances", "a map property: |ratio - 1| allowed", tolerances);
  for (const auto& entry : tolerances) {
    const std::string key = entry.first.as<std::string>();
    const double value = context.FiniteDouble(entry.second, "tolerances." + key);
    if (!(value > 0 && value < 10))
      context.Fail("tolerances." + key, "expected 0 < tolerance < 10");
    config.tolerances[key] = value;
  }
  return config;
}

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

struct Rows {
  std::vector<FidelityRow> rows;
  const ReportConfig* config = nullptr;
  void Add(const std::string& sensor, bool checked, const std::string& property,
           const std::string& condition, double model, double anchor, const std::string& source) {
    FidelityRow row;
    row.sensor = sensor;
    row.property = property;
    row.condition = condition;
    row.model = model;
    row.anchor = anchor;
    row.ratio = anchor != 0 ? model / anchor : 0.0;
    row.source = source;
    const auto tolerance = config->tolerances.find(property);
    row.checked = checked && tolerance != config->tolerances.end();
    row.tolerance = tolerance != config->tolerances.end() ? tolerance->second : 0.0;
    rows.push_back(row);
  }
};

std::string Metres(double z) { return Fixed(z, 2) + " m"; }

void MeasureDepthScenes(const ReportConfig& config, const ModelSpec& model,
                        const sim::DepthCameraConfig& camera, Rows* rows,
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
void MeasureCaptures(const ReportConfig& config, const ModelSpec& model, Rows* rows,
                     std::ostringstream* curves) {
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

void MeasureLaser(const ReportConfig& config, const sim::SimulationConfig& base, Rows* rows,
                  std::ostringstream* sigma_curve, std::ostringstream* crenel_curve,
                  std::ostringstream* dropout_curve) {
  const sim::LaserConfig& laser = base.laser;
  std::uint64_t stream = 1000000;
  // Random error: a white wall at normal incidence, the beams within 10 deg of the front.
  for (double range : config.laser_ranges) {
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
    if (used == 0) continue;
    const double sigma = std::sqrt(variance / used);
    const double bound = range <= 1.0 ? 0.010 : 0.01 * range;  // the datasheet's accuracy
    rows->Add("laser", true, "laser_range_sigma", "white wall, range " + Metres(range), sigma,
              0.5 * bound, kLaserSigma);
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

// ---------------------------------------------------------------------------- output

std::string FormatNumber(double value) {
  // Metres and degrees to a micrometre / microdegree: stable bytes, enough digits.
  return std::abs(value) >= 1.0 ? Fixed(value, 4) : Fixed(value, 6);
}

std::string FidelityCsv(const std::vector<FidelityRow>& rows) {
  std::ostringstream out;
  out << "sensor,property,condition,model,anchor,ratio,source\n";
  for (const FidelityRow& row : rows) {
    out << row.sensor << "," << row.property << "," << CsvField(row.condition) << ","
        << FormatNumber(row.model) << "," << FormatNumber(row.anchor) << "," << Fixed(row.ratio, 4)
        << "," << CsvField(row.source) << "\n";
  }
  return out.str();
}

std::string Readme(const ReportConfig& config, const std::vector<FidelityRow>& rows) {
  std::ostringstream out;
  out << "# Sensor models against their measured anchors\n\n"
      << "Made by `lkcalib experiment experiments/sensors.yaml --out results/sensors` and\n"
      << "`/usr/bin/python3 scripts/plot_sensors.py results/sensors` (both run by\n"
      << "`scripts/reproduce`). Every row of `sensor_fidelity.csv` names its source; a row is\n"
      << "checked when its model is (`checked` in the config) and its property has a tolerance\n"
      << "there, and `tests/experiments` fails when a checked row leaves it.\n\n";
  std::map<std::string, std::pair<int, int>> summary;  // sensor/property: held, checked
  for (const FidelityRow& row : rows) {
    if (!row.checked) continue;
    auto& entry = summary[row.sensor + " " + row.property];
    entry.second++;
    entry.first += row.Holds();
  }
  out << "| sensor and property | rows within tolerance |\n|---|---|\n";
  for (const auto& [name, count] : summary)
    out << "| " << name << " | " << count.first << " / " << count.second << " |\n";
  out << "\n## Ratios (model / anchor)\n\n"
      << "| sensor | property | condition | model | anchor | ratio | tolerance |\n"
      << "|---|---|---|---|---|---|---|\n";
  for (const FidelityRow& row : rows) {
    out << "| " << row.sensor << " | " << row.property << " | " << row.condition << " | "
        << FormatNumber(row.model) << " | " << FormatNumber(row.anchor) << " | "
        << Fixed(row.ratio, 3) << " | "
        << (row.checked ? "±" + Fixed(100 * row.tolerance, 0) + " %" + (row.Holds() ? "" : " FAILS")
                        : "reported")
        << " |\n";
  }
  out << "\n## Sources\n\n";
  std::set<std::string> sources;
  for (const FidelityRow& row : rows) sources.insert(row.source);
  for (const std::string& source : sources) out << "- " << source << "\n";
  out << "\nFigures: `depth_sigma.png` (depth sigma against distance with both measured\n"
      << "curves), `laser_sigma.png`, `crenels.png` (amplitude against incidence and range,\n"
      << "with the paper's point), `dropouts.png` (rate against incidence). Config: `"
      << fs::path(config.path).filename().string() << "`, seed " << config.seed << ".\n";
  return out.str();
}

}  // namespace

bool FidelityRow::Holds() const { return !checked || std::abs(ratio - 1.0) <= tolerance; }

bool IsSensorReportConfig(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  return root.IsMap() && root["format"] && root["format"].IsScalar() &&
         root["format"].Scalar() == "lkcalib-sensors/1";
}

SensorReport BuildSensorReport(const std::string& config_path, const std::string& command) {
  const ReportConfig config = ReadReportConfig(config_path);
  Rows rows;
  rows.config = &config;
  std::ostringstream depth_curves, laser_curve, crenel_curve, dropout_curve;
  depth_curves << "model,scene,incidence_deg,z_m,sigma_m,khoshelham_m,nguyen_m\n";
  laser_curve << "range_m,sigma_m,datasheet_half_bound_m\n";
  crenel_curve << "range_m,incidence_deg,amplitude_m\n";
  dropout_curve << "incidence_deg,segment_loss_rate,dark_loss_rate\n";
  YAML::Node resolved(YAML::NodeType::Map);
  for (const ModelSpec& model : config.models) {
    const sim::SimulationConfig sim = sim::ParseSimulationConfig(
        MergeYaml(LoadYamlWithBase(config.simulate), model.overlay), config.simulate);
    resolved[model.name] = sim.resolved["depth_camera"];
    MeasureDepthScenes(config, model, sim.depth_camera, &rows, &depth_curves);
    MeasureCaptures(config, model, &rows, &depth_curves);
  }
  const sim::SimulationConfig base =
      sim::ParseSimulationConfig(LoadYamlWithBase(config.simulate), config.simulate);
  resolved["laser"] = base.resolved["laser"];
  MeasureLaser(config, base, &rows, &laser_curve, &crenel_curve, &dropout_curve);

  SensorReport report;
  report.rows = rows.rows;
  report.fidelity_csv = FidelityCsv(report.rows);
  report.depth_csv = depth_curves.str();
  report.laser_csv = laser_curve.str();
  report.crenel_csv = crenel_curve.str();
  report.dropout_csv = dropout_curve.str();
  report.readme = Readme(config, report.rows);
  report.run_yaml = FormatReportRunYaml(command, config_path, "resolved_sensors", resolved);
  return report;
}

SensorReport RunSensorReport(const std::string& config_path, const std::string& out_folder) {
  SensorReport report =
      BuildSensorReport(config_path, "lkcalib experiment " + config_path + " --out " + out_folder);
  std::error_code ec;
  fs::create_directories(out_folder, ec);
  if (ec) throw InputError(out_folder + ": cannot create the results folder: " + ec.message());
  const fs::path out(out_folder);
  WriteFileAtomically((out / "sensor_fidelity.csv").string(), report.fidelity_csv);
  WriteFileAtomically((out / "depth_sigma.csv").string(), report.depth_csv);
  WriteFileAtomically((out / "laser_sigma.csv").string(), report.laser_csv);
  WriteFileAtomically((out / "crenels.csv").string(), report.crenel_csv);
  WriteFileAtomically((out / "dropouts.csv").string(), report.dropout_csv);
  WriteFileAtomically((out / "README.md").string(), report.readme);
  WriteFileAtomically((out / "run.yaml").string(), report.run_yaml);
  return report;
}

}  // namespace lkcalib
