#include "sim/simulator.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/dataset.h"
#include "lkcalib/io/geometry_yaml.h"
#include "lkcalib/io/yaml_fields.h"

namespace lkcalib::sim {
namespace {

// Strict map reading: every key must be known, so a typo is an error, not a default.
// Every value read, or defaulted, is recorded in `resolved` (the config as parsed).
class Section {
 public:
  Section(const YAML::Node& node, const YamlContext& context, std::string name,
          const std::set<std::string>& keys, YAML::Node resolved)
      : node_(node), context_(context), name_(std::move(name)), resolved_(resolved) {
    present_ = node_.IsDefined() && !node_.IsNull();
    if (!present_) return;
    if (!node_.IsMap()) context_.Fail(name_, "a map", node_);
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      if (!keys.count(key)) context_.Fail(name_ + "." + key, "unknown key");
    }
  }
  void Get(const char* key, double* value) const {
    if (Has(key)) *value = context_.FiniteDouble(node_[key], Field(key));
    resolved_[key] = *value;
  }
  void Get(const char* key, int* value) const {
    if (Has(key)) *value = context_.Integer(node_[key], Field(key));
    resolved_[key] = *value;
  }
  void Get(const char* key, bool* value) const {
    if (Has(key)) *value = context_.Bool(node_[key], Field(key));
    resolved_[key] = *value;
  }
  void Get(const char* key, std::string* value) const {
    if (Has(key)) *value = context_.String(node_[key], Field(key));
    resolved_[key] = *value;
  }
  bool Has(const char* key) const { return present_ && node_[key].IsDefined(); }
  YAML::Node Child(const char* key) const { return Has(key) ? node_[key] : YAML::Node(); }
  std::string Field(const char* key) const { return name_.empty() ? key : name_ + "." + key; }

 private:
  YAML::Node node_;
  bool present_ = false;
  const YamlContext& context_;
  std::string name_;
  mutable YAML::Node resolved_;  // a handle: writes reach the caller's tree
};

void Check(bool ok, const std::string& error, const YamlContext& context) {
  if (!ok) context.Fail("config", error);
}

}  // namespace

SimulationConfig ReadSimulationConfig(const std::string& path) {
  return ParseSimulationConfig(LoadYamlWithBase(path), path);
}

std::string DescribeUnitError(const DepthCameraConfig& camera) {
  std::string text;
  auto add = [&text](const char* name, double value, const char* unit) {
    text += (text.empty() ? "" : ", ") + std::string(name) + " " + Fixed(value, 2) + " " + unit;
  };
  if (camera.unit_fx > 0 && camera.unit_fx != camera.fx) add("unit_fx", camera.unit_fx, "px");
  if (camera.unit_fy > 0 && camera.unit_fy != camera.fy) add("unit_fy", camera.unit_fy, "px");
  if (camera.unit_disparity_offset_px != 0)
    add("unit_disparity_offset_px", camera.unit_disparity_offset_px, "px");
  return text;
}

DepthCorrection TrueDepthCorrection(const DepthCameraConfig& camera) {
  DepthCorrection unit;
  if (camera.unit_fx > 0) unit.scale = camera.unit_fx / camera.fx;
  unit.disparity_offset_px = camera.unit_disparity_offset_px;
  return unit;
}

SimulationConfig ParseSimulationConfig(const YAML::Node& root, const std::string& path) {
  const YamlContext context(path, "");
  SimulationConfig config;
  YAML::Node& resolved = config.resolved;
  resolved = YAML::Node(YAML::NodeType::Map);
  const Section top(root, context, "",
                    {"format", "seed", "threads", "poses", "write_raw_disparity", "roi_growth",
                     "rig", "depth_camera", "laser", "target", "sampler", "scene", "description"},
                    resolved);
  std::string format;
  top.Get("format", &format);
  if (format != "lkcalib-sim/1")
    context.Fail("format", "expected 'lkcalib-sim/1', got '" + format + "'");
  if (top.Has("seed")) {
    long long seed = 0;
    if (!YAML::convert<long long>::decode(root["seed"], seed) || seed < 0) {
      context.Fail("seed", "a non-negative integer", root["seed"]);
    }
    config.seed = static_cast<std::uint64_t>(seed);
  }
  resolved["seed"] = config.seed;
  top.Get("threads", &config.threads);
  top.Get("poses", &config.poses);
  top.Get("write_raw_disparity", &config.write_raw_disparity);
  top.Get("roi_growth", &config.roi_growth);
  if (config.threads < 1 || config.threads > 64) context.Fail("threads", "expected 1..64");
  if (config.poses < 1 || config.poses > 1000) context.Fail("poses", "expected 1..1000");
  if (!(config.roi_growth >= 0 && config.roi_growth <= 5))
    context.Fail("roi_growth", "expected 0..5");

  const Section rig(top.Child("rig"), context, "rig", {"depth_from_laser", "laser_height"},
                    resolved["rig"]);
  if (rig.Has("depth_from_laser")) {
    config.rig.depth_from_laser =
        ParseTransform(rig.Child("depth_from_laser"), context, "rig.depth_from_laser");
  }
  resolved["rig"]["depth_from_laser"] =
      LoadYamlString(FormatTransform(config.rig.depth_from_laser), "");
  rig.Get("laser_height", &config.rig.laser_height);
  if (!(config.rig.laser_height > 0)) context.Fail("rig.laser_height", "expected > 0 m");

  DepthCameraConfig& d = config.depth_camera;
  const Section depth(
      top.Child("depth_camera"), context, "depth_camera",
      {"width", "height", "fx", "fy", "cx", "cy", "baseline", "subpixel_steps",
       "disparity_noise_px", "lateral_jitter_px", "lateral_jitter_mode", "nguyen_axial_noise",
       "min_range", "max_range", "raw_offset", "unit_fx", "unit_fy", "unit_disparity_offset_px"},
      resolved["depth_camera"]);
  depth.Get("width", &d.width);
  depth.Get("height", &d.height);
  depth.Get("fx", &d.fx);
  depth.Get("fy", &d.fy);
  depth.Get("cx", &d.cx);
  depth.Get("cy", &d.cy);
  depth.Get("baseline", &d.baseline);
  depth.Get("subpixel_steps", &d.subpixel_steps);
  depth.Get("disparity_noise_px", &d.disparity_noise_px);
  depth.Get("lateral_jitter_px", &d.lateral_jitter_px);
  depth.Get("lateral_jitter_mode", &d.lateral_jitter_mode);
  depth.Get("nguyen_axial_noise", &d.nguyen_axial_noise);
  depth.Get("min_range", &d.min_range);
  depth.Get("max_range", &d.max_range);
  depth.Get("raw_offset", &d.raw_offset);
  depth.Get("unit_fx", &d.unit_fx);
  depth.Get("unit_fy", &d.unit_fy);
  depth.Get("unit_disparity_offset_px", &d.unit_disparity_offset_px);

  LaserConfig& l = config.laser;
  const Section laser(top.Child("laser"), context, "laser",
                      {"angle_min", "angle_increment", "beams", "range_min", "range_max",
                       "noise_sigma_near", "noise_near_limit", "noise_fraction_far", "bias_black",
                       "bias_incidence_gain", "bias_reference_range", "bias_range_exponent",
                       "dropout_max", "dropout_onset_deg", "dropout_width_deg", "min_return_cosine",
                       "mixed_pixels", "beam_divergence", "mixed_pixel_jump"},
                      resolved["laser"]);
  laser.Get("angle_min", &l.angle_min);
  laser.Get("angle_increment", &l.angle_increment);
  laser.Get("beams", &l.beams);
  laser.Get("range_min", &l.range_min);
  laser.Get("range_max", &l.range_max);
  laser.Get("noise_sigma_near", &l.noise_sigma_near);
  laser.Get("noise_near_limit", &l.noise_near_limit);
  laser.Get("noise_fraction_far", &l.noise_fraction_far);
  laser.Get("bias_black", &l.bias_black);
  laser.Get("bias_incidence_gain", &l.bias_incidence_gain);
  laser.Get("bias_reference_range", &l.bias_reference_range);
  laser.Get("bias_range_exponent", &l.bias_range_exponent);
  laser.Get("dropout_max", &l.dropout_max);
  laser.Get("dropout_onset_deg", &l.dropout_onset_deg);
  laser.Get("dropout_width_deg", &l.dropout_width_deg);
  laser.Get("min_return_cosine", &l.min_return_cosine);
  laser.Get("mixed_pixels", &l.mixed_pixels);
  laser.Get("beam_divergence", &l.beam_divergence);
  laser.Get("mixed_pixel_jump", &l.mixed_pixel_jump);

  TargetConfig& t = config.target;
  const Section target(top.Child("target"), context, "target",
                       {"pattern", "width", "height", "square", "band_centre", "band_height",
                        "marker_size", "albedo_black", "albedo_white"},
                       resolved["target"]);
  target.Get("pattern", &t.pattern);
  target.Get("width", &t.width);
  target.Get("height", &t.height);
  target.Get("square", &t.square);
  target.Get("band_centre", &t.band_centre);
  target.Get("band_height", &t.band_height);
  target.Get("marker_size", &t.marker_size);
  target.Get("albedo_black", &t.albedo_black);
  target.Get("albedo_white", &t.albedo_white);
  l.albedo_black = t.albedo_black;  // the laser's darkness scale is the target's print
  l.albedo_white = t.albedo_white;

  PoseSamplerConfig& s = config.sampler;
  const Section sampler(top.Child("sampler"), context, "sampler",
                        {"min_distance", "max_distance", "max_azimuth_deg", "max_yaw_deg",
                         "max_pitch_deg", "max_height_jitter", "max_attempts"},
                        resolved["sampler"]);
  sampler.Get("min_distance", &s.min_distance);
  sampler.Get("max_distance", &s.max_distance);
  sampler.Get("max_azimuth_deg", &s.max_azimuth_deg);
  sampler.Get("max_yaw_deg", &s.max_yaw_deg);
  sampler.Get("max_pitch_deg", &s.max_pitch_deg);
  sampler.Get("max_height_jitter", &s.max_height_jitter);
  sampler.Get("max_attempts", &s.max_attempts);

  SceneConfig& c = config.scene;
  const Section scene(top.Child("scene"), context, "scene",
                      {"floor", "floor_albedo", "back_wall_distance", "side_wall_distance",
                       "wall_albedo", "furniture", "robot_height"},
                      resolved["scene"]);
  if (scene.Has("furniture")) {
    const YAML::Node list = scene.Child("furniture");
    if (!list.IsSequence()) context.Fail("scene.furniture", "a list of tables and chairs", list);
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string name = "scene.furniture[" + std::to_string(i) + "]";
      YAML::Node resolved_item(YAML::NodeType::Map);
      const Section item(list[i], context, name,
                         {"kind", "x", "y", "yaw_deg", "width", "depth", "height", "leg", "albedo"},
                         resolved_item);
      Furniture piece;
      item.Get("kind", &piece.kind);
      if (piece.kind == "chair") {
        piece.width = piece.depth = 0.45;
        piece.height = 0.45;
        piece.leg = 0.03;
      } else if (piece.kind == "wall") {
        piece.width = 1.0;
        piece.depth = 0.05;
        piece.height = 1.2;
      }
      item.Get("x", &piece.x);
      item.Get("y", &piece.y);
      item.Get("yaw_deg", &piece.yaw_deg);
      item.Get("width", &piece.width);
      item.Get("depth", &piece.depth);
      item.Get("height", &piece.height);
      item.Get("leg", &piece.leg);
      item.Get("albedo", &piece.albedo);
      if (piece.kind != "table" && piece.kind != "chair" && piece.kind != "wall") {
        context.Fail(name + ".kind",
                     "expected 'table', 'chair' or 'wall', got '" + piece.kind + "'");
      }
      if (piece.kind == "wall") {
        if (!(piece.width > 0 && piece.depth > 0 && piece.height > 0.05)) {
          context.Fail(name, "expected width > 0, depth (thickness) > 0, height > 5 cm");
        }
      } else if (!(piece.width > 2 * piece.leg && piece.depth > 2 * piece.leg &&
                   piece.height > 0.05 && piece.leg > 0)) {
        context.Fail(name, "expected width and depth > 2 legs, height > 5 cm, leg > 0");
      }
      config.scene.furniture.push_back(piece);
      resolved["scene"]["furniture"].push_back(resolved_item);
    }
  }
  scene.Get("floor", &c.floor);
  scene.Get("floor_albedo", &c.floor_albedo);
  scene.Get("back_wall_distance", &c.back_wall_distance);
  scene.Get("side_wall_distance", &c.side_wall_distance);
  scene.Get("wall_albedo", &c.wall_albedo);
  if (scene.Has("robot_height")) {  // recorded only when given: older runs stay as they were
    scene.Get("robot_height", &c.robot_height);
    if (!(c.robot_height > 0.01 && c.robot_height <= 5.0))
      context.Fail("scene.robot_height", "expected 0.01-5 m above the floor");
  }

  std::string error;
  Check(d.Check(&error), error, context);
  Check(l.Check(&error), error, context);
  Check(t.Check(&error), error, context);
  Check(s.Check(&error), error, context);
  return config;
}

void BuildCalibrationScene(const SimulationConfig& config, const RigidTransform& world_from_target,
                           Scene* scene) {
  Rectangle target;
  target.world_from_surface = world_from_target;
  target.width = config.target.width;
  target.height = config.target.height;
  target.albedo = MakeTargetAlbedo(config.target);
  target.is_target = true;
  target.name = "target";
  scene->AddRectangle(target);

  const double floor_z = -config.rig.laser_height;
  const double far = config.scene.back_wall_distance, side = config.scene.side_wall_distance;
  if (config.scene.floor) {
    Rectangle floor;  // s = x, t = y, normal +z
    floor.world_from_surface.translation = Eigen::Vector3d(-1.0, -side, floor_z);
    floor.width = far + 1.0;
    floor.height = 2 * side;
    floor.uniform_albedo = config.scene.floor_albedo;
    floor.name = "floor";
    scene->AddRectangle(floor);
  }
  const double wall_height = 3.0;
  Rectangle back;  // facing the sensors: s = -y, t = z, normal -x
  back.world_from_surface.rotation << 0, 0, -1, -1, 0, 0, 0, 1, 0;
  back.world_from_surface.translation = Eigen::Vector3d(far, side, floor_z);
  back.width = 2 * side;
  back.height = wall_height;
  back.uniform_albedo = config.scene.wall_albedo;
  back.name = "back wall";
  scene->AddRectangle(back);
  for (double sign : {-1.0, 1.0}) {
    Rectangle wall;  // s = x, t = z, normal towards the centre
    wall.world_from_surface.rotation.col(0) = Eigen::Vector3d::UnitX();
    wall.world_from_surface.rotation.col(1) = Eigen::Vector3d::UnitZ();
    wall.world_from_surface.rotation.col(2) =
        Eigen::Vector3d::UnitX().cross(Eigen::Vector3d::UnitZ());
    wall.world_from_surface.translation = Eigen::Vector3d(-1.0, sign * side, floor_z);
    wall.width = far + 1.0;
    wall.height = wall_height;
    wall.uniform_albedo = config.scene.wall_albedo;
    wall.name = "side wall";
    scene->AddRectangle(wall);
  }
  for (size_t i = 0; i < config.scene.furniture.size(); ++i)
    AddFurniture(config.scene.furniture[i], floor_z, static_cast<int>(i), scene);
  scene->Commit();
}

void AddFurniture(const Furniture& piece, double floor_z, int index, Scene* scene) {
  RigidTransform world_from_piece;
  world_from_piece.rotation =
      Eigen::AngleAxisd(piece.yaw_deg * 3.14159265358979323846 / 180.0, Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  world_from_piece.translation = Eigen::Vector3d(piece.x, piece.y, floor_z);
  const double hx = piece.depth / 2, hy = piece.width / 2, top = 0.03;
  if (piece.kind == "wall") {  // a panel standing on the floor
    scene->AddBox(Eigen::Vector3d(-hx, -hy, 0), Eigen::Vector3d(hx, hy, piece.height), piece.albedo,
                  "wall panel", world_from_piece, index);
    return;
  }
  // The top (table) or seat (chair) as a thin slab on four legs at its corners.
  scene->AddBox(Eigen::Vector3d(-hx, -hy, piece.height - top),
                Eigen::Vector3d(hx, hy, piece.height), piece.albedo, piece.kind + " top",
                world_from_piece, index);
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const Eigen::Vector3d corner(sx * (hx - piece.leg / 2), sy * (hy - piece.leg / 2), 0.0);
      scene->AddBox(corner - Eigen::Vector3d(piece.leg / 2, piece.leg / 2, 0),
                    corner + Eigen::Vector3d(piece.leg / 2, piece.leg / 2, piece.height - top),
                    piece.albedo, piece.kind + " leg", world_from_piece, index);
    }
  }
  if (piece.kind == "chair") {  // a backrest at the far side (+x of the chair)
    scene->AddBox(Eigen::Vector3d(hx - piece.leg, -hy, piece.height),
                  Eigen::Vector3d(hx, hy, piece.height + 0.45), piece.albedo, "chair back",
                  world_from_piece, index);
  }
}

std::vector<std::optional<double>> TrueObstacleRanges(const Scene& scene, const LaserConfig& laser,
                                                      double floor_z, double robot_height,
                                                      std::vector<int>* furniture) {
  std::vector<std::optional<double>> ranges(static_cast<size_t>(laser.beams));
  if (furniture != nullptr) furniture->assign(ranges.size(), -1);
  const int heights = static_cast<int>(std::floor(robot_height / 0.01 + 1e-9));
  for (int beam = 0; beam < laser.beams; ++beam) {
    const double angle = laser.angle_min + beam * laser.angle_increment;
    const Eigen::Vector3d direction(std::cos(angle), std::sin(angle), 0.0);
    for (int k = 1; k <= heights; ++k) {
      const Eigen::Vector3d origin(0.0, 0.0, floor_z + 0.01 * k);
      const Hit hit = scene.Intersect(origin, direction, 0.0, 1e3);
      if (!hit.valid || (ranges[beam] && *ranges[beam] <= hit.distance)) continue;
      ranges[beam] = hit.distance;
      if (furniture != nullptr) (*furniture)[beam] = scene.rectangles()[hit.surface].furniture;
    }
  }
  return ranges;
}

std::vector<RigidTransform> SampleCaptureTargets(const SimulationConfig& config) {
  return SampleTargetPoses(config.poses, config.sampler, config.target, config.rig,
                           config.depth_camera, config.seed);
}

void SimulatePose(const SimulationConfig& config, int j, const RigidTransform& world_from_target,
                  const DepthOutputs& outputs, SimulatedPose* pose) {
  const RigidTransform& depth_from_laser = config.rig.depth_from_laser;
  const RigidTransform world_from_depth = depth_from_laser.Inverse();  // world = laser frame
  const RigidTransform world_from_laser;                               // identity
  Scene scene;
  BuildCalibrationScene(config, world_from_target, &scene);
  // A hurried user's box: the board's corners as the camera images them (its own
  // pinhole), their box grown so it takes in floor and background.
  const DepthCameraConfig& camera = config.depth_camera;
  const double fx = camera.unit_fx > 0 ? camera.unit_fx : camera.fx;
  const double fy = camera.unit_fy > 0 ? camera.unit_fy : camera.fy;
  double u_min = camera.width, v_min = camera.height, u_max = -1, v_max = -1;
  bool in_front = true;
  for (const auto& [s, t] : {std::pair<double, double>{0, 0},
                             {config.target.width, 0},
                             {config.target.width, config.target.height},
                             {0, config.target.height}}) {
    const Eigen::Vector3d corner =
        depth_from_laser * (world_from_target * Eigen::Vector3d(s, t, 0));
    if (!(corner.z() > 0.05)) in_front = false;
    const double u = fx * corner.x() / corner.z() + camera.cx;
    const double v = fy * corner.y() / corner.z() + camera.cy;
    u_min = std::min(u_min, u);
    v_min = std::min(v_min, v);
    u_max = std::max(u_max, u);
    v_max = std::max(v_max, v);
  }
  pose->roi.reset();
  if (in_front && u_max >= 0 && v_max >= 0 && u_min < camera.width && v_min < camera.height) {
    const double grow_u = config.roi_growth * (u_max - u_min);
    const double grow_v = config.roi_growth * (v_max - v_min);
    RegionOfInterest roi;
    roi.box = std::array<int, 4>{
        std::max(0, static_cast<int>(std::floor(u_min - grow_u))),
        std::max(0, static_cast<int>(std::floor(v_min - grow_v))),
        std::min(camera.width - 1, static_cast<int>(std::ceil(u_max + grow_u))),
        std::min(camera.height - 1, static_cast<int>(std::ceil(v_max + grow_v)))};
    pose->roi = roi;
  }
  DepthOutputs wanted = outputs;
  if (outputs.region && pose->roi) wanted.region = pose->roi->box;  // the ROI only
  RenderDepthFrame(scene, world_from_depth, config.depth_camera, config.seed,
                   2 * static_cast<std::uint64_t>(j) + 1, config.threads, &pose->frame, wanted);
  const LaserScan scan = SimulateScan(scene, world_from_laser, config.laser, config.seed,
                                      2 * static_cast<std::uint64_t>(j) + 2);
  LaserScanRecord& record = pose->scan;
  record = LaserScanRecord();
  int first = -1, last = -1;
  for (int beam = 0; beam < config.laser.beams; ++beam) {
    record.angles.push_back(config.laser.angle_min + beam * config.laser.angle_increment);
    record.ranges.push_back(scan.valid[beam] ? std::optional<double>(scan.ranges[beam])
                                             : std::nullopt);
    record.intensities.push_back(scan.valid[beam] ? std::optional<double>(scan.intensities[beam])
                                                  : std::nullopt);
    if (scan.on_target[beam]) {
      if (first < 0) first = beam;
      last = beam;
    }
  }
  const Eigen::Vector3d normal_in_depth =
      depth_from_laser.rotation * world_from_target.rotation.col(2);
  const Eigen::Vector3d origin_in_depth = depth_from_laser * world_from_target.translation;
  pose->plane_in_depth = Plane{normal_in_depth, normal_in_depth.dot(origin_in_depth)}.Canonical();
  pose->laser_beams = {std::max(first, 0), std::max(last, 0)};
  pose->obstacle_ranges.clear();
  pose->obstacle_furniture.clear();
  if (config.scene.robot_height > 0) {
    pose->obstacle_ranges =
        TrueObstacleRanges(scene, config.laser, -config.rig.laser_height, config.scene.robot_height,
                           &pose->obstacle_furniture);
  }
}

DepthIntrinsics DatasetIntrinsics(const DepthCameraConfig& camera) {
  return {camera.width, camera.height, camera.fx,       camera.fy,
          camera.cx,    camera.cy,     camera.baseline, 0.001};
}

void Simulate(const SimulationConfig& config, const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(folder) / "depth", ec);
  fs::create_directories(fs::path(folder) / "laser", ec);
  fs::create_directories(fs::path(folder) / "masks", ec);
  if (config.scene.robot_height > 0) fs::create_directories(fs::path(folder) / "obstacles", ec);
  if (ec) throw InputError(folder + ": cannot create the dataset folder: " + ec.message());

  const std::vector<RigidTransform> targets = SampleCaptureTargets(config);
  Dataset dataset;
  dataset.folder = folder;
  dataset.source = "simulated: lkcalib simulate, target " + config.target.pattern + ", seed " +
                   std::to_string(config.seed);
  dataset.depth_camera = DatasetIntrinsics(config.depth_camera);
  // The raw frames' conversion (z = 8 fx b / (raw_offset - raw)), when they are written.
  if (config.write_raw_disparity) dataset.depth_camera.raw_offset = config.depth_camera.raw_offset;
  dataset.laser = {config.laser.angle_min, config.laser.angle_increment, config.laser.beams,
                   config.laser.range_min, config.laser.range_max};
  dataset.depth_from_laser = config.rig.depth_from_laser;
  const bool show_progress = isatty(STDERR_FILENO);
  DepthOutputs outputs;
  outputs.raw_disparity = config.write_raw_disparity;
  SimulatedPose simulated;

  for (int j = 0; j < config.poses; ++j) {
    SimulatePose(config, j, targets[j], outputs, &simulated);
    const DepthFrame& frame = simulated.frame;
    const std::string stem = PoseStem(j);
    DatasetPose pose;
    pose.id = j;
    pose.depth = "depth/" + stem + ".png";
    pose.laser = "laser/" + stem + ".csv";
    WritePng16(dataset.Path(pose.depth), frame.width, frame.height, frame.depth_mm);
    if (config.write_raw_disparity) {
      pose.depth_raw = "depth/" + stem + "_raw.png";
      WritePng16(dataset.Path(pose.depth_raw), frame.width, frame.height, frame.raw_disparity);
    }
    WriteFileAtomically(dataset.Path(pose.laser), FormatLaserCsv(simulated.scan));
    PoseGroundTruth truth;
    truth.plane_in_depth = simulated.plane_in_depth;
    truth.mask = "masks/" + stem + ".png";
    truth.laser_beams = simulated.laser_beams;
    WritePng8(dataset.Path(truth.mask), frame.width, frame.height, frame.target_mask);
    if (!simulated.obstacle_ranges.empty()) {
      truth.obstacle_ranges = "obstacles/" + stem + ".csv";
      LaserScanRecord obstacles;
      obstacles.angles = simulated.scan.angles;
      obstacles.ranges = simulated.obstacle_ranges;
      WriteFileAtomically(dataset.Path(truth.obstacle_ranges), FormatRangesCsv(obstacles));
    }
    pose.ground_truth = truth;
    pose.roi = simulated.roi;
    dataset.poses.push_back(pose);
    if (show_progress)
      std::cerr << "\rsimulate: pose " << j + 1 << "/" << config.poses << std::flush;
  }
  if (show_progress) std::cerr << "\n";
  WriteManifest(dataset);
}

}  // namespace lkcalib::sim
