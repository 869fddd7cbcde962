// `lkcalib export --calibration FILE [--method rt] --format urdf|ros1-tf|ros2-tf|yaml
// [--parent-frame NAME] [--child-frame NAME] [--inverse] [--output FILE]`: one method of a
// lkcalib-calibration/1 file in the form a robot's description takes
// (io/calibration_export.h); to stdout, or atomically to --output.
#include <iostream>
#include <memory>

#include "lkcalib/cli/commands.h"
#include "lkcalib/common/error.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/calibration.h"
#include "lkcalib/io/calibration_export.h"

namespace lkcalib {

CommandRunner AddExportCommand(CLI::App* app) {
  struct Args {
    std::string calibration, method = "rt", format, output;
    ExportOptions options;
  };
  auto args = std::make_shared<Args>();
  app->add_option("--calibration", args->calibration, "lkcalib-calibration/1 file")->required();
  app->add_option("--method", args->method, "Which method of the file")->capture_default_str();
  app->add_option("--format", args->format, "urdf, ros1-tf, ros2-tf or yaml")->required();
  app->add_option("--parent-frame", args->options.parent_frame,
                  "Parent frame (default camera_depth_optical_frame, or camera_color_optical_frame "
                  "for a camera_from_laser calibration; laser with --inverse)");
  app->add_option("--child-frame", args->options.child_frame,
                  "Child frame (default laser; camera_depth_optical_frame with --inverse)");
  app->add_flag("--inverse", args->options.inverse,
                "Export laser_from_depth (the depth camera in the laser's frame)");
  app->add_option("--output", args->output, "File to write (default: stdout)");
  return [args] {
    const std::optional<ExportFormat> format = ParseExportFormat(args->format);
    if (!format)
      throw InputError("--format: expected urdf, ros1-tf, ros2-tf or yaml, got '" + args->format +
                       "'");
    args->options.format = *format;
    const CalibrationFile file = ReadCalibration(args->calibration);
    const CalibratedMethod& method = file.Method(args->method, "--method");
    args->options.camera_frame = file.parent_frame;
    const std::string text = FormatExport(method.depth_from_laser, method.covariance, args->options,
                                          method.name, args->calibration);
    if (args->output.empty()) {
      std::cout << text;
    } else {
      WriteFileAtomically(args->output, text);
      std::cout << "wrote " << args->output << "\n";
    }
    return 0;
  };
}

}  // namespace lkcalib
