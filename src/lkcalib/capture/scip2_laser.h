// A Hokuyo URG/UTM/UST laser over SCIP 2.0 (capture/scip2_protocol.h), through a serial
// device (`serial:PATH[:BAUD]`, a USB-ACM port or a tty) or TCP (`tcp:HOST:PORT`).
//
// Opening switches the device to SCIP 2.0 (`SCIP2.0`), reads `VV`, `II` and `PP` (steps,
// angles and range limits come from PP, never from a model table) and turns the laser
// on (`BM`). Scans are single (`GD`, or `GS` for 2-character data) or streamed (`MD`/`MS`
// with a scan count). Every line's checksum is checked; a corrupted or truncated reply is
// dropped and the command sent again; garbage between replies is skipped; a reply not
// received within the timeout is a timeout. When the device vanishes (the serial port or
// the connection closes, or it stops answering) the driver closes it, opens it again until
// `reconnect_s` has passed, re-initialises it and repeats the command. Values below 20 mm
// are the device's error codes: those beams, and ranges outside [DMIN, DMAX], are empty.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "lkcalib/capture/scip2_protocol.h"
#include "lkcalib/sensor/laser_scan.h"

namespace lkcalib {

// A device that failed (did not answer, answered an error, vanished for good): the
// message names the device and what it said.
class DeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Scip2Options {
  double timeout_s = 1.0;        // a reply must be complete within this
  double reconnect_s = 5.0;      // how long to keep trying to reopen a vanished device
  int retries = 3;               // a command is sent again this often after a bad reply
  bool three_characters = true;  // GD/MD (3 characters a value) or GS/MS (2)
};

class Scip2Laser {
 public:
  // `spec`: serial:PATH[:BAUD] or tcp:HOST:PORT. Throws DeviceError.
  Scip2Laser(const std::string& spec, const Scip2Options& options = Scip2Options());
  ~Scip2Laser();
  Scip2Laser(const Scip2Laser&) = delete;
  Scip2Laser& operator=(const Scip2Laser&) = delete;

  const std::string& spec() const { return spec_; }
  const scip2::SensorParameters& parameters() const { return parameters_; }
  const std::map<std::string, std::string>& version() const { return version_; }
  // II at opening: the device's state (LASR, SCSP, STAT, ...).
  const std::map<std::string, std::string>& state() const { return state_; }
  // The beams from AMIN to AMAX: angles, increment and range limits from PP.
  LaserGeometry Geometry() const;

  // One scan (GD/GS).
  LaserScanRecord Scan();
  // `count` consecutive scans of one MD/MS stream.
  std::vector<LaserScanRecord> Stream(int count);
  // Laser off (QT); also done by the destructor.
  void Stop();

  int reconnections() const { return reconnections_; }
  int dropped_replies() const { return dropped_replies_; }
  // Why the last reply was dropped (a checksum, a length), for diagnostics.
  const std::string& last_problem() const { return last_problem_; }

 private:
  void Connect();     // open the transport (once)
  void Initialise();  // SCIP2.0, VV, II, PP, BM
  void Reconnect(const std::string& why);
  void Close();
  void Send(const std::string& command);
  // The next reply whose echo starts with `echo_prefix`, within the timeout; empty on
  // timeout; throws DeviceError when the transport fails.
  std::optional<scip2::Reply> Receive(const std::string& echo_prefix, double timeout_s);
  // Sends `command` and returns its checked reply, retrying and reconnecting.
  scip2::Reply Exchange(const std::string& command, bool key_value_lines);
  LaserScanRecord ToRecord(const scip2::ScanData& scan) const;

  std::string spec_;
  Scip2Options options_;
  int fd_ = -1;
  bool is_tcp_ = false;
  std::string path_, host_;
  int port_ = 0, baud_ = 115200;
  scip2::ReplyReader reader_;
  scip2::SensorParameters parameters_;
  std::map<std::string, std::string> version_, state_;
  int reconnections_ = 0, dropped_replies_ = 0;
  bool laser_on_ = false;
  std::string last_problem_;  // BM sent since the last QT (GD needs it; MD turns it on itself)
};

}  // namespace lkcalib
