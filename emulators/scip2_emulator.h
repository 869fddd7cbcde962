// A SCIP 2.0 device (a Hokuyo URG-04LX) that serves given scans over a pseudo-terminal or
// TCP on 127.0.0.1, for testing drivers without a laser (issue "Capture from real
// devices"). Written from the protocol specification on its own, without the driver's
// code: its encoder, checksums and framing are independent of capture/scip2_protocol.h.
//
// It answers SCIP2.0 (as a device still in SCIP 1.1 does), VV, PP, II, BM, QT, GD/GS and
// MD/MS (with a scan count, or endless until QT). Faults, each every N-th scan reply
// (0 = never): a corrupted checksum, garbage bytes before the reply, a reply truncated
// half-way; a stall (no answer for `stall_s`) on the N-th command; and a vanishing device
// (the pty's master or the TCP listener closed after the N-th scan, then reopened after
// `vanish_s`, at the same pty number when the kernel gives it back).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace lkcalib {
namespace emulators {

struct Scip2Faults {
  int corrupt_checksum_every = 0;
  int garbage_every = 0;
  int truncate_every = 0;
  int stall_on_command = 0;  // the N-th command (1-based) gets no answer for stall_s
  double stall_s = 0.0;
  int vanish_after_scans = 0;  // after this many scan replies the device disappears
  double vanish_s = 1.0;
};

struct Scip2DeviceModel {
  // The URG-04LX's PP values.
  int amin = 44, amax = 725, afrt = 384, ares = 1024, dmin = 20, dmax = 5600, scan_rpm = 600;
  std::string model = "URG-04LX(Hokuyo Automatic Co.,Ltd.)";
  std::string serial = "H0000000";
};

// Served per step from AMIN to AMAX (mm, values below 20 are error codes); scans are served
// in turn, cyclically.
using Scip2Scan = std::vector<std::uint32_t>;

class Scip2Emulator {
 public:
  Scip2Emulator(Scip2DeviceModel model, std::vector<Scip2Scan> scans, Scip2Faults faults);
  ~Scip2Emulator();

  // Opens a pty (its slave path in `endpoint()`, "/dev/pts/N") or a TCP listener on
  // 127.0.0.1:`port` (0: any free port; "127.0.0.1:PORT" in `endpoint()`).
  void OpenPty();
  void ListenTcp(int port);
  const std::string& endpoint() const { return endpoint_; }

  // Serves until `stop` is set (checked every 50 ms); `on_endpoint` is called with the new
  // endpoint after a vanished device comes back.
  void Serve(const std::atomic<bool>& stop,
             const std::function<void(const std::string&)>& on_endpoint = nullptr);

  int commands() const { return commands_; }
  int scans_served() const { return scans_served_; }

 private:
  std::string Answer(const std::string& command);  // the reply bytes (without stream data)
  std::string ScanReply(const std::string& echo, const std::string& status, int start, int end,
                        int cluster, int width);
  void Write(int fd, const std::string& bytes);
  void CloseDevice();

  Scip2DeviceModel model_;
  std::vector<Scip2Scan> scans_;
  Scip2Faults faults_;
  bool is_pty_ = false;
  int tcp_port_ = 0;
  int master_ = -1, slave_keep_ = -1, listener_ = -1, client_ = -1;
  std::string endpoint_;
  bool laser_on_ = false;
  int commands_ = 0, scans_served_ = 0, scan_replies_ = 0, next_scan_ = 0;
  std::uint32_t clock_ms_ = 0;
  // An MD/MS stream in progress.
  struct Stream {
    bool active = false;
    std::string command;  // without the count
    int start = 0, end = 0, cluster = 1, width = 3, remaining = 0;
    bool endless = false;
  } stream_;
};

}  // namespace emulators
}  // namespace lkcalib
