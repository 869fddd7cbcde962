// `lkcalib record`: a calibration dataset from real devices, pose by pose (issue
// "Capture from real devices"): per pose the per-beam median of K laser scans (one SCIP 2.0
// stream, capture/scip2_laser.h) and one Kinect depth frame with its raw disparity and
// accelerometer (capture/freenect_kinect.h); a pose has only what the devices given give.
// Every pose's files are written atomically (io/atomic_file.h), then the manifest, so Ctrl-C, a
// device failure or SIGKILL leaves every finished pose and a manifest `extract` reads.
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "lkcalib/capture/freenect_kinect.h"
#include "lkcalib/capture/scip2_laser.h"
#include "lkcalib/cli/commands.h"
#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/dataset.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

struct RecordArgs {
  std::string kinect, laser, out, trigger;
  int poses = 0, average = 5;
  DepthIntrinsics depth;
};

std::string LiveLine(Scip2Laser* laser, FreenectKinect* kinect, const DepthIntrinsics& depth) {
  std::ostringstream line;
  if (laser) {
    const LaserScanRecord scan = laser->Scan();
    int valid = 0, near = 0;
    for (const auto& r : scan.ranges) {
      valid += r.has_value();
      near += r && *r < 4.0;
    }
    line << "laser " << near << " beams within 4 m (" << valid << " valid)";
  }
  if (kinect) {
    const KinectFrame frame = kinect->Grab();
    const std::vector<std::uint16_t> mm = RawToDepth(frame.raw, depth);
    const double valid = static_cast<double>(std::count_if(mm.begin(), mm.end(),
                                                           [](std::uint16_t v) { return v; })) /
                         static_cast<double>(mm.size());
    line << (laser ? "; " : "") << "depth " << std::fixed << std::setprecision(0) << 100 * valid
         << " % valid";
  }
  return line.str();
}

int RunRecord(RecordArgs args) {
  if (args.kinect.empty() && args.laser.empty())
    throw InputError("record: expected --kinect, --laser or both");
  if (args.poses < 1) throw InputError("--poses: expected at least 1");
  if (args.average < 1) throw InputError("--average: expected at least 1 scan");
  if (args.trigger.empty()) args.trigger = isatty(STDIN_FILENO) ? "enter" : "interval:0";
  double interval = -1.0;
  if (args.trigger.rfind("interval:", 0) == 0) {
    std::istringstream in(args.trigger.substr(9));
    if (!(in >> interval) || !in.eof() || !(interval >= 0) || !std::isfinite(interval))
      throw InputError("--trigger: expected enter or interval:SECONDS (>= 0), got '" +
                       args.trigger + "'");
  } else if (args.trigger != "enter") {
    throw InputError("--trigger: expected enter or interval:SECONDS, got '" + args.trigger + "'");
  }
  if (fs::exists(fs::path(args.out) / "dataset.yaml"))
    throw InputError(args.out + ": already holds a dataset (dataset.yaml): choose another --out");
  if (!args.kinect.empty() && !(args.depth.raw_offset > 0))
    throw InputError("--raw-offset: expected the Kinect's positive raw offset");
  std::error_code ec;
  fs::create_directories(fs::path(args.out) / "depth", ec);
  fs::create_directories(fs::path(args.out) / "laser", ec);
  if (ec) throw InputError(args.out + ": cannot create the dataset folder: " + ec.message());

  Dataset dataset;
  dataset.folder = args.out;
  dataset.source = "recorded: lkcalib record";
  dataset.depth_camera = args.depth;
  std::unique_ptr<Scip2Laser> laser;
  std::unique_ptr<FreenectKinect> kinect;
  int done = 0;
  try {
    if (!args.laser.empty()) {
      laser = std::make_unique<Scip2Laser>(args.laser);
      dataset.laser = laser->Geometry();
      std::cout << "laser " << args.laser << ": " << laser->parameters().model << ", "
                << dataset.laser.beams << " beams\n";
    }
    if (!args.kinect.empty()) kinect = std::make_unique<FreenectKinect>(args.kinect);
    WriteManifest(dataset);  // an empty dataset, valid from the start
    for (int j = 0; j < args.poses; ++j) {
      if (interval < 0) {  // enter: a live line until the Enter key
        std::cout << "pose " << j << ": place the target, then press Enter\n";
        while (true) {
          std::cout << "\r  " << LiveLine(laser.get(), kinect.get(), args.depth) << "   "
                    << std::flush;
          pollfd p{STDIN_FILENO, POLLIN, 0};
          if (poll(&p, 1, 300) > 0) {
            std::string ignored;
            if (!std::getline(std::cin, ignored)) throw InputError("record: stdin closed");
            break;
          }
        }
        std::cout << "\n";
      } else if (j > 0 && interval > 0) {
        std::this_thread::sleep_for(std::chrono::duration<double>(interval));
      }
      DatasetPose pose;
      pose.id = j;
      const std::string stem = PoseStem(j);
      std::string summary;
      if (laser) {
        const LaserScanRecord median = MedianScan(laser->Stream(args.average));
        pose.laser = "laser/" + stem + ".csv";
        WriteFileAtomically(dataset.Path(pose.laser), FormatLaserCsv(median));
        const long valid = std::count_if(median.ranges.begin(), median.ranges.end(),
                                         [](const auto& r) { return r.has_value(); });
        summary += "laser " + std::to_string(valid) + " valid beams (median of " +
                   std::to_string(args.average) + ")";
      }
      if (kinect) {
        const KinectFrame frame = kinect->Grab();
        pose.depth = "depth/" + stem + ".png";
        pose.depth_raw = "depth/" + stem + "_raw.png";
        WritePng16(dataset.Path(pose.depth_raw), 640, 480, frame.raw);
        const std::vector<std::uint16_t> depth = RawToDepth(frame.raw, args.depth);
        WritePng16(dataset.Path(pose.depth), 640, 480, depth);
        pose.accelerometer = frame.accelerometer;
        const long valid =
            std::count_if(depth.begin(), depth.end(), [](std::uint16_t v) { return v; });
        summary += std::string(summary.empty() ? "" : "; ") + "depth " +
                   std::to_string(100 * valid / static_cast<long>(depth.size())) + " % valid";
      }
      dataset.poses.push_back(pose);
      WriteManifest(dataset);  // atomically: the finished poses, always readable
      ++done;
      std::cout << "pose " << j << ": " << summary << std::endl;
    }
  } catch (const DeviceError& error) {
    std::cerr << "lkcalib: record: " << error.what() << "; " << done << " pose(s) kept in "
              << args.out << "\n";
    return 1;
  }
  std::cout << "wrote " << args.out << " (" << done << " poses)\n";
  return 0;
}

}  // namespace

CommandRunner AddRecordCommand(CLI::App* app) {
  auto args = std::make_shared<RecordArgs>();
  args->depth.raw_offset = 1090;  // libfreenect / ROS: z = 8 fx b / (doff - raw), doff ~ 1090
  app->add_option("--kinect", args->kinect, "freenect or freenect:INDEX (libfreenect)");
  app->add_option("--laser", args->laser, "serial:PATH[:BAUD] or tcp:HOST:PORT (SCIP 2.0)");
  app->add_option("--poses", args->poses, "Number of poses to record")->required();
  app->add_option("--average", args->average, "Laser scans a pose (per-beam median)")
      ->capture_default_str();
  app->add_option("--trigger", args->trigger,
                  "enter (default on a terminal: a live line until Enter) or interval:SECONDS");
  app->add_option("--out", args->out, "Dataset folder to create")->required();
  app->add_option("--depth-fx", args->depth.fx, "Kinect depth focal length (px)")
      ->capture_default_str();
  app->add_option("--depth-fy", args->depth.fy, "")->capture_default_str();
  app->add_option("--depth-cx", args->depth.cx, "")->capture_default_str();
  app->add_option("--depth-cy", args->depth.cy, "")->capture_default_str();
  app->add_option("--baseline", args->depth.baseline, "Kinect projector-camera baseline (m)")
      ->capture_default_str();
  app->add_option("--raw-offset", args->depth.raw_offset,
                  "Raw 11-bit value at infinite range (z = 8 fx b / (raw_offset - raw))")
      ->capture_default_str();
  return [args] { return RunRecord(*args); };
}

}  // namespace lkcalib
