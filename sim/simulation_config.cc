#include "sim/simulation_config.h"

#include <filesystem>

#include "lkcalib/common/format.h"
#include "lkcalib/io/depth_unit_file.h"
#include "lkcalib/io/geometry_yaml.h"
#include "lkcalib/io/yaml_section.h"

namespace lkcalib::sim {
namespace {

void Check(bool ok, const std::string& error, const YamlContext& context) {
  if (!ok) context.Fail("config", error);
}

// The plain keys of each map, in the order run.yaml records them. Ranges that involve
// two keys (min_range < max_range, ...) are each struct's Check.
const YamlFieldTable<DepthCameraConfig> kDepthCameraFields = {
    {"width", &DepthCameraConfig::width, "image width, px"},
    {"height", &DepthCameraConfig::height, "image height, px"},
    {"fx", &DepthCameraConfig::fx, "nominal focal length along u, px (what the driver uses)"},
    {"fy", &DepthCameraConfig::fy, "nominal focal length along v, px"},
    {"cx", &DepthCameraConfig::cx, "principal point u, px"},
    {"cy", &DepthCameraConfig::cy, "principal point v, px"},
    {"baseline", &DepthCameraConfig::baseline, "projector-camera baseline, m"},
    {"subpixel_steps", &DepthCameraConfig::subpixel_steps, "disparity steps a pixel (8: 1/8 px)"},
    {"disparity_noise_px", &DepthCameraConfig::disparity_noise_px, "disparity sigma, px"},
    {"lateral_jitter_px", &DepthCameraConfig::lateral_jitter_px, "lateral jitter sigma, px"},
    {"lateral_jitter_mode", &DepthCameraConfig::lateral_jitter_mode, "edge or ray"},
    {"nguyen_axial_noise", &DepthCameraConfig::nguyen_axial_noise, "Nguyen et al.'s axial sigma"},
    {"min_range", &DepthCameraConfig::min_range, "nearest valid depth, m"},
    {"max_range", &DepthCameraConfig::max_range, "farthest valid depth, m"},
    {"raw_offset", &DepthCameraConfig::raw_offset, "raw 11-bit value = raw_offset - 8 d"},
    {"unit_fx", &DepthCameraConfig::unit_fx, "the unit's true focal length, px (0: nominal)"},
    {"unit_fy", &DepthCameraConfig::unit_fy, "the unit's true focal length along v, px"},
    {"unit_disparity_offset_px", &DepthCameraConfig::unit_disparity_offset_px,
     "the unit's disparity offset, px"},
    {"disparity_distortion", &DepthCameraConfig::disparity_distortion,
     "a depth unit file whose disparity distortion map the unit has (empty: none)"},
};

const YamlFieldTable<LaserConfig> kLaserFields = {
    {"angle_min", &LaserConfig::angle_min, "first beam's angle, rad"},
    {"angle_increment", &LaserConfig::angle_increment, "angle between beams, rad"},
    {"beams", &LaserConfig::beams, "beams a scan"},
    {"range_min", &LaserConfig::range_min, "shortest valid range, m"},
    {"range_max", &LaserConfig::range_max, "longest valid range, m"},
    {"noise_sigma_near", &LaserConfig::noise_sigma_near, "range sigma up to noise_near_limit, m"},
    {"noise_near_limit", &LaserConfig::noise_near_limit, "where the far noise starts, m"},
    {"noise_fraction_far", &LaserConfig::noise_fraction_far, "range sigma beyond, of the range"},
    {"noise_sigma_max", &LaserConfig::noise_sigma_max, "range sigma at most this, m (0: no cap)",
     0.0},
    {"bias_black", &LaserConfig::bias_black, "range bias on the black print, m"},
    {"bias_incidence_gain", &LaserConfig::bias_incidence_gain, "bias growth with 1/cos - 1"},
    {"bias_reference_range", &LaserConfig::bias_reference_range, "range of bias_black, m"},
    {"bias_range_exponent", &LaserConfig::bias_range_exponent, "bias growth with the range"},
    {"dropout_max", &LaserConfig::dropout_max, "dropout probability at grazing incidence"},
    {"dropout_onset_deg", &LaserConfig::dropout_onset_deg, "incidence where dropouts start, deg"},
    {"dropout_width_deg", &LaserConfig::dropout_width_deg, "width of the dropout onset, deg"},
    {"min_return_cosine", &LaserConfig::min_return_cosine, "no return below this cos(incidence)"},
    {"mixed_pixels", &LaserConfig::mixed_pixels, "mix ranges across a depth jump"},
    {"beam_divergence", &LaserConfig::beam_divergence, "full footprint angle, rad"},
    {"mixed_pixel_jump", &LaserConfig::mixed_pixel_jump, "range spread that mixes, m"},
};

const YamlFieldTable<TargetConfig> kTargetFields = {
    {"pattern", &TargetConfig::pattern, "chessboard, modified, charuco or aprilgrid"},
    {"width", &TargetConfig::width, "board width, m"},
    {"height", &TargetConfig::height, "board height, m"},
    {"square", &TargetConfig::square, "chessboard square side (aprilgrid: tag side), m"},
    {"band_centre", &TargetConfig::band_centre, "modified: band centre above the bottom, m"},
    {"band_height", &TargetConfig::band_height, "modified: band height, m"},
    {"marker_size", &TargetConfig::marker_size, "modified: marker side, m"},
    {"charuco_marker", &TargetConfig::charuco_marker, "charuco: ArUco marker side, m"},
    {"dictionary", &TargetConfig::dictionary,
     "charuco: OpenCV's dictionary name; aprilgrid: AprilTag family"},
    {"tag_spacing", &TargetConfig::tag_spacing, "aprilgrid: gap between tags, in tag sides"},
    {"albedo_black", &TargetConfig::albedo_black, "near-infrared albedo of the black print"},
    {"albedo_white", &TargetConfig::albedo_white, "and of the white paper"},
};

// color_camera: the image, the optics and the sensor; distortion and camera_from_depth are
// read by hand.
struct ColorFields {
  bool render = true;
  int width = 640, height = 480;
  double fx = 525, fy = 525, cx = 319.5, cy = 239.5;
  std::vector<double> distortion = {0, 0, 0, 0, 0};
  int samples = 2;
  double ambient = 0.35, blur_sigma_px = 0.5, noise_sigma = 2.0, exposure = 255.0;
};
const YamlFieldTable<ColorFields> kColorFields = {
    {"render", &ColorFields::render, "render its images (false: the rig has it, this capture not)"},
    {"width", &ColorFields::width, "image width, px", 1, 16384},
    {"height", &ColorFields::height, "image height, px", 1, 16384},
    {"fx", &ColorFields::fx, "focal length along u, px"},
    {"fy", &ColorFields::fy, "focal length along v, px"},
    {"cx", &ColorFields::cx, "principal point u, px"},
    {"cy", &ColorFields::cy, "principal point v, px"},
    {"distortion", &ColorFields::distortion, "plumb_bob k1 k2 p1 p2 k3"},
    {"samples", &ColorFields::samples, "rays a pixel along each axis", 1, 8},
    {"ambient", &ColorFields::ambient, "light share independent of incidence", 0, 1},
    {"blur_sigma_px", &ColorFields::blur_sigma_px, "Gaussian blur sigma, px", 0, 5},
    {"noise_sigma", &ColorFields::noise_sigma, "sensor noise sigma, grey levels", 0, 50},
    {"exposure", &ColorFields::exposure, "grey level of a white surface facing the camera", 1,
     1000},
};

void ReadColorCamera(const YamlSection& top, const YamlContext& context, ColorCameraConfig* config,
                     YAML::Node resolved) {
  if (!top.Has("color_camera")) return;
  const YamlSection section(top.Child("color_camera"), context, "color_camera",
                            KeysOf(kColorFields, {"camera_from_depth"}), resolved);
  ColorFields fields;
  section.Read(kColorFields, &fields);
  if (fields.distortion.size() != 5)
    context.Fail("color_camera.distortion", "expected 5 values (k1 k2 p1 p2 k3), got " +
                                                std::to_string(fields.distortion.size()));
  config->enabled = fields.render;
  PinholeCamera& camera = config->camera;
  camera.width = fields.width, camera.height = fields.height;
  camera.fx = fields.fx, camera.fy = fields.fy, camera.cx = fields.cx, camera.cy = fields.cy;
  camera.distortion = LensDistortion::kBrownConrady;
  std::copy(fields.distortion.begin(), fields.distortion.end(), camera.coefficients.begin());
  config->samples = fields.samples;
  config->ambient = fields.ambient, config->blur_sigma_px = fields.blur_sigma_px;
  config->noise_sigma = fields.noise_sigma, config->exposure = fields.exposure;
  if (section.Has("camera_from_depth"))
    config->camera_from_depth = ParseTransform(section.Child("camera_from_depth"), context,
                                               "color_camera.camera_from_depth");
  resolved["camera_from_depth"] = LoadYamlString(FormatTransform(config->camera_from_depth), "");
  std::string error;
  if (!config->Check(&error)) context.Fail("color_camera", error);
}

const YamlFieldTable<PoseSamplerConfig> kSamplerFields = {
    {"min_distance", &PoseSamplerConfig::min_distance, "nearest band centre from the laser, m"},
    {"max_distance", &PoseSamplerConfig::max_distance, "farthest, m"},
    {"max_azimuth_deg", &PoseSamplerConfig::max_azimuth_deg, "target direction off ahead, deg"},
    {"max_yaw_deg", &PoseSamplerConfig::max_yaw_deg, "turn about the vertical, deg"},
    {"max_pitch_deg", &PoseSamplerConfig::max_pitch_deg, "tilt about the board's horizontal"},
    {"max_height_jitter", &PoseSamplerConfig::max_height_jitter, "band centre off the scan, m"},
    {"max_attempts", &PoseSamplerConfig::max_attempts, "draws before giving up"},
};

const YamlFieldTable<SceneConfig> kSceneFields = {
    {"floor", &SceneConfig::floor, "a floor under the rig"},
    {"floor_albedo", &SceneConfig::floor_albedo, "its albedo"},
    {"back_wall_distance", &SceneConfig::back_wall_distance, "wall ahead of the laser, m"},
    {"side_wall_distance", &SceneConfig::side_wall_distance, "walls left and right, m"},
    {"wall_albedo", &SceneConfig::wall_albedo, "their albedo"},
};

const YamlFieldTable<Furniture> kFurnitureSizes = {
    {"x", &Furniture::x, "centre ahead of the laser, m"},
    {"y", &Furniture::y, "centre to the left, m"},
    {"yaw_deg", &Furniture::yaw_deg, "turn about the vertical, deg"},
    {"width", &Furniture::width, "top or seat width, m (a wall: its length)"},
    {"depth", &Furniture::depth, "top or seat depth, m (a wall: its thickness)"},
    {"height", &Furniture::height, "height above the floor, m"},
    {"leg", &Furniture::leg, "square leg section, m"},
    {"elevation", &Furniture::elevation, "a wall panel's lower edge above the floor, m"},
    {"albedo", &Furniture::albedo, "albedo of every surface"},
};

Furniture ReadFurniture(const YAML::Node& node, const YamlContext& context, const std::string& name,
                        const YAML::Node& resolved) {
  const YamlSection item(node, context, name, KeysOf(kFurnitureSizes, {"kind"}), resolved);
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
  item.Read(kFurnitureSizes, &piece);
  if (piece.kind != "table" && piece.kind != "chair" && piece.kind != "wall") {
    context.Fail(name + ".kind", "expected 'table', 'chair' or 'wall', got '" + piece.kind + "'");
  }
  if (piece.kind == "wall") {
    if (!(piece.width > 0 && piece.depth > 0 && piece.height > 0.05 && piece.elevation >= 0)) {
      context.Fail(name,
                   "expected width > 0, depth (thickness) > 0, height > 5 cm, elevation >= 0");
    }
  } else if (piece.elevation != 0) {
    context.Fail(name + ".elevation", "expected only on a wall panel (a table stands on its legs)");
  } else if (!(piece.width > 2 * piece.leg && piece.depth > 2 * piece.leg && piece.height > 0.05 &&
               piece.leg > 0)) {
    context.Fail(name, "expected width and depth > 2 legs, height > 5 cm, leg > 0");
  }
  return piece;
}

void ReadScene(const YamlSection& top, const YamlContext& context, SceneConfig* scene_config,
               YAML::Node resolved) {
  const YamlSection scene(top.Child("scene"), context, "scene",
                          KeysOf(kSceneFields, {"furniture", "robot_height"}), resolved);
  if (scene.Has("furniture")) {
    const YAML::Node list = scene.Child("furniture");
    if (!list.IsSequence()) context.Fail("scene.furniture", "a list of tables and chairs", list);
    for (size_t i = 0; i < list.size(); ++i) {
      YAML::Node resolved_item(YAML::NodeType::Map);
      scene_config->furniture.push_back(ReadFurniture(
          list[i], context, "scene.furniture[" + std::to_string(i) + "]", resolved_item));
      resolved["furniture"].push_back(resolved_item);
    }
  }
  scene.Read(kSceneFields, scene_config);
  if (scene.Has("robot_height")) {  // recorded only when given: older runs stay as they were
    scene.Get("robot_height", &scene_config->robot_height);
    const double height = scene_config->robot_height;
    if (!(height > 0.01 && height <= 5.0))
      context.Fail("scene.robot_height", "expected 0.01-5 m above the floor");
  }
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
  const YamlSection top(
      root, context, "",
      {"format", "seed", "threads", "poses", "write_raw_disparity", "roi_growth", "write_roi",
       "rig", "depth_camera", "laser", "target", "sampler", "scene", "color_camera", "description"},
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
  top.Get("threads", &config.threads, 1, 64);
  top.Get("poses", &config.poses, 1, 1000);
  top.Get("write_raw_disparity", &config.write_raw_disparity);
  top.Get("roi_growth", &config.roi_growth, 0, 5);
  top.Get("write_roi", &config.write_roi);

  const YamlSection rig(top.Child("rig"), context, "rig", {"depth_from_laser", "laser_height"},
                        resolved["rig"]);
  if (rig.Has("depth_from_laser")) {
    config.rig.depth_from_laser =
        ParseTransform(rig.Child("depth_from_laser"), context, "rig.depth_from_laser");
  }
  resolved["rig"]["depth_from_laser"] =
      LoadYamlString(FormatTransform(config.rig.depth_from_laser), "");
  rig.Get("laser_height", &config.rig.laser_height);
  if (!(config.rig.laser_height > 0)) context.Fail("rig.laser_height", "expected > 0 m");

  YamlSection(top.Child("depth_camera"), context, "depth_camera", KeysOf(kDepthCameraFields),
              resolved["depth_camera"])
      .Read(kDepthCameraFields, &config.depth_camera);
  if (!config.depth_camera.disparity_distortion.empty()) {
    std::filesystem::path file = config.depth_camera.disparity_distortion;
    if (file.is_relative()) file = std::filesystem::path(path).parent_path() / file;
    const DepthUnit unit = ReadDepthUnit(file.string());
    if (!unit.distortion)
      context.Fail(
          "depth_camera.disparity_distortion",
          "expected a depth unit with a disparity distortion map, " + file.string() + " has none");
    config.depth_camera.distortion_map = std::make_shared<DisparityDistortion>(*unit.distortion);
  }
  YamlSection(top.Child("laser"), context, "laser", KeysOf(kLaserFields), resolved["laser"])
      .Read(kLaserFields, &config.laser);
  YamlSection(top.Child("target"), context, "target", KeysOf(kTargetFields), resolved["target"])
      .Read(kTargetFields, &config.target);
  config.laser.albedo_black = config.target.albedo_black;  // the laser's darkness scale is the
  config.laser.albedo_white = config.target.albedo_white;  // target's print
  YamlSection(top.Child("sampler"), context, "sampler", KeysOf(kSamplerFields), resolved["sampler"])
      .Read(kSamplerFields, &config.sampler);
  ReadScene(top, context, &config.scene, resolved["scene"]);
  ReadColorCamera(top, context, &config.color_camera, resolved["color_camera"]);

  std::string error;
  Check(config.depth_camera.Check(&error), error, context);
  Check(config.laser.Check(&error), error, context);
  Check(config.target.Check(&error), error, context);
  Check(config.sampler.Check(&error), error, context);
  return config;
}

}  // namespace lkcalib::sim
