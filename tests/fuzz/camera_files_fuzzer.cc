// libFuzzer target: the colour camera's small YAML files, each input through every reader:
// lkcalib-target/1 (io/target.h, then its points and its file form), the camera_info YAML
// (io/camera_info_yaml.h, then projected and unprojected through the model) and
// lkcalib-prior/1 (io/prior_file.h).
#include "fuzz_common.h"
#include "lkcalib/io/camera_info_yaml.h"
#include "lkcalib/io/prior_file.h"
#include "lkcalib/io/target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lkcalib_fuzz::ExpectParsedOrInputError("fuzz.yaml", [&] {
    const lkcalib::BoardTarget target = lkcalib::ParseTarget(text, "fuzz.yaml");
    if (target.Points().empty()) __builtin_trap();
    lkcalib::ParseTarget(lkcalib::FormatTarget(target), "again.yaml");
  });
  lkcalib_fuzz::ExpectParsedOrInputError("fuzz.yaml", [&] {
    const lkcalib::CameraInfoFile file = lkcalib::ParseCameraInfoYaml(text, "fuzz.yaml");
    const Eigen::Vector2d pixel = file.camera.Project(Eigen::Vector3d(0.1, -0.05, 1.0));
    file.camera.Unproject(pixel);
  });
  return lkcalib_fuzz::ExpectParsedOrInputError(
      "fuzz.yaml", [&] { lkcalib::ParsePriorFile(text, "fuzz.yaml"); });
}
