// lkcalib-scip2-emulator: a SCIP 2.0 URG-04LX (sim/scip2_emulator.h) on a pty or on TCP
// 127.0.0.1, serving the laser scans of a dataset (the simulator's, `lkcalib simulate`) in
// turn, beams without a return as the device's error code 6. Prints "endpoint PATH" (or
// "endpoint 127.0.0.1:PORT") on stdout, again when a vanished device comes back, and serves
// until SIGINT/SIGTERM.
#include <CLI/CLI.hpp>
#include <atomic>
#include <cmath>
#include <csignal>
#include <iostream>

#include "emulators/scip2_emulator.h"
#include "lkcalib/common/error.h"
#include "lkcalib/io/dataset.h"

namespace {
std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"A SCIP 2.0 laser (URG-04LX) on a pty or TCP, serving a dataset's scans"};
  std::string dataset;
  int tcp_port = -1, only_pose = -1;
  lkcalib::emulators::Scip2Faults faults;
  app.add_option("--dataset", dataset, "Dataset folder whose laser scans are served")->required();
  app.add_option("--tcp", tcp_port, "Listen on 127.0.0.1:PORT (0: any) instead of a pty");
  app.add_option("--pose", only_pose, "Serve only this pose's scan (every scan the same)");
  app.add_option("--corrupt-checksum-every", faults.corrupt_checksum_every,
                 "Corrupt one line's checksum in every N-th scan reply");
  app.add_option("--garbage-every", faults.garbage_every, "Garbage bytes before every N-th scan");
  app.add_option("--truncate-every", faults.truncate_every, "Truncate every N-th scan reply");
  app.add_option("--stall-on-command", faults.stall_on_command,
                 "Do not answer the N-th command (1-based) ...");
  app.add_option("--stall-s", faults.stall_s, "... and stay silent this long (s)");
  app.add_option("--vanish-after-scans", faults.vanish_after_scans,
                 "Close the device after N scan replies ...");
  app.add_option("--vanish-s", faults.vanish_s, "... and reopen it after this long (s)");
  CLI11_PARSE(app, argc, argv);
  try {
    const lkcalib::Dataset data = lkcalib::ReadDataset(dataset);
    const lkcalib::emulators::Scip2DeviceModel model;
    const double step = 2.0 * M_PI / model.ares;
    std::vector<lkcalib::emulators::Scip2Scan> scans;
    for (const lkcalib::DatasetPose& pose : data.poses) {
      const std::string file = data.LaserFile(pose);
      if ((only_pose >= 0 && pose.id != only_pose) || file.empty()) continue;
      const lkcalib::LaserScanRecord record =
          lkcalib::ReadLaserCsv(data.Path(file), data.Laser().laser);
      lkcalib::emulators::Scip2Scan scan(model.amax - model.amin + 1, 6);  // 6: an error code
      for (size_t i = 0; i < record.angles.size(); ++i) {
        const int s = static_cast<int>(std::lround(record.angles[i] / step)) + model.afrt;
        if (s < model.amin || s > model.amax || !record.ranges[i]) continue;
        scan[s - model.amin] = static_cast<std::uint32_t>(std::lround(*record.ranges[i] * 1000.0));
      }
      scans.push_back(scan);
    }
    if (scans.empty()) throw lkcalib::InputError(dataset + ": poses: no laser scan to serve");
    lkcalib::emulators::Scip2Emulator emulator(model, scans, faults);
    if (tcp_port >= 0) {
      emulator.ListenTcp(tcp_port);
    } else {
      emulator.OpenPty();
    }
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    std::signal(SIGPIPE, SIG_IGN);
    std::cout << "endpoint " << emulator.endpoint() << std::endl;
    emulator.Serve(g_stop, [](const std::string& endpoint) {
      std::cout << "endpoint " << endpoint << std::endl;
    });
    return 0;
  } catch (const lkcalib::InputError& error) {
    std::cerr << "lkcalib-scip2-emulator: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "lkcalib-scip2-emulator: " << error.what() << "\n";
    return 1;
  }
}
