// `lkcalib <subcommand>`: bad input exits 2 with one line naming the file, the field
// and what was expected; an internal failure exits 1.
#include <CLI/CLI.hpp>
#include <iostream>
#include <map>

#include "lkcalib/cli/commands.h"
#include "lkcalib/common/error.h"
#include "lkcalib/common/version.h"
#include "lkcalib/vision/board_detection.h"

namespace {

int Run(int argc, char** argv) {
  lkcalib::UseSerialOpenCv();  // the same views give the same bits (vision/board_detection.h)
  CLI::App app{"lkcalib: calibrate a 2D laser range finder against a depth camera"};
  app.set_version_flag("--version", lkcalib::VersionLine());
  app.require_subcommand(1);
  std::map<CLI::App*, lkcalib::CommandRunner> runners;
  auto add = [&](const char* name, const char* description,
                 lkcalib::CommandRunner (*register_command)(CLI::App*)) {
    CLI::App* sub = app.add_subcommand(name, description);
    runners[sub] = register_command(sub);
  };
  add("calibrate", "Calibrate from plane-line correspondences with every solver of the paper",
      &lkcalib::AddCalibrateCommand);
  add("generate", "Write synthetic plane-line correspondences with known ground truth",
      &lkcalib::AddGenerateCommand);
  add("extract", "Extract plane-line correspondences (RANSAC plane, laser line) from a dataset",
      &lkcalib::AddExtractCommand);
  add("experiment",
      "Run an experiment config: simulate, extract, calibrate, tables (paper Tables 1-3)",
      &lkcalib::AddExperimentCommand);
  add("import",
      "Import a ROS1 bag, a ROS 2 MCAP or sqlite3 bag, TUM RGB-D depth, PCD or laser CSV scans "
      "as a dataset",
      &lkcalib::AddImportCommand);
  add("laser-noise",
      "Measure a laser's random range error per beam and by range from a static recording",
      &lkcalib::AddLaserNoiseCommand);
  add("camera-intrinsics",
      "Calibrate the colour camera's intrinsics from its views of the board (camera_info YAML)",
      &lkcalib::AddCameraIntrinsicsCommand);
  add("overlay",
      "Draw the laser points into each colour image by camera_from_laser, coloured by their "
      "distance to the board plane",
      &lkcalib::AddOverlayCommand);
  add("rig",
      "Calibrate laser, depth camera and colour camera as one rig from the same poses: the three "
      "links jointly, the loop between them, given links tested",
      &lkcalib::AddRigCommand);
  add("plan",
      "Where to hold the board next: the candidate pose that most increases the information "
      "of the extrinsic (D-optimal), or a whole capture plan (--poses 0)",
      &lkcalib::AddPlanCommand);
  add("report",
      "One self-contained HTML page of a calibration: residuals, 3-D view, overlays, "
      "uncertainty, the model choice and the next pose",
      &lkcalib::AddReportCommand);
  add("fuse",
      "Fuse each pose's depth frame into its laser scan with a calibration (paper Section 4)",
      &lkcalib::AddFuseCommand);
  add("export", "Export a calibration as a URDF joint, a ROS 1 or ROS 2 static transform, or YAML",
      &lkcalib::AddExportCommand);
  add("record", "Record a dataset from a Kinect (libfreenect) and a SCIP 2.0 laser, pose by pose",
      &lkcalib::AddRecordCommand);
#ifdef LKCALIB_HAVE_EMBREE
  add("simulate", "Simulate a laser + Kinect calibration capture (Embree) into a dataset folder",
      &lkcalib::AddSimulateCommand);
  add("sweep", "Run a Monte-Carlo sweep: every method against the truth and the Cramer-Rao bound",
      &lkcalib::AddSweepCommand);
  add("sweep-merge", "Merge the shards of a sweep into the files of an unsharded run",
      &lkcalib::AddSweepMergeCommand);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "lkcalib: " << lkcalib::EscapeNonPrintable(e.what()) << " (see --help)\n";
    return 2;
  }
  try {
    for (auto& [sub, run] : runners) {
      if (sub->parsed()) return run();
    }
  } catch (const lkcalib::InputError& e) {
    std::cerr << "lkcalib: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "lkcalib: internal error: " << lkcalib::EscapeNonPrintable(e.what()) << "\n";
    return 1;
  }
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (...) {
    std::cerr << "lkcalib: internal error\n";
    return 1;
  }
}
