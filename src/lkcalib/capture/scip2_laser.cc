#include "lkcalib/capture/scip2_laser.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

namespace lkcalib {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

speed_t BaudConstant(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 500000:
    case 750000:  // not a termios speed; USB-ACM ignores the speed anyway
      return B500000;
    default:
      return 0;
  }
}

bool ParseNumber(const std::string& text, int* value) {
  if (text.empty() || text.size() > 9) return false;
  for (char c : text)
    if (c < '0' || c > '9') return false;
  *value = std::stoi(text);
  return true;
}

}  // namespace

Scip2Laser::Scip2Laser(const std::string& spec, const Scip2Options& options)
    : spec_(spec), options_(options) {
  const std::string usage = "laser " + spec + ": expected serial:PATH[:BAUD] or tcp:HOST:PORT";
  if (spec.rfind("serial:", 0) == 0) {
    path_ = spec.substr(7);
    const size_t colon = path_.rfind(':');
    if (colon != std::string::npos) {
      if (!ParseNumber(path_.substr(colon + 1), &baud_) || BaudConstant(baud_) == 0)
        throw DeviceError(usage + " (BAUD one of 9600 ... 500000)");
      path_ = path_.substr(0, colon);
    }
    if (path_.empty()) throw DeviceError(usage);
  } else if (spec.rfind("tcp:", 0) == 0) {
    is_tcp_ = true;
    const std::string rest = spec.substr(4);
    const size_t colon = rest.rfind(':');
    if (colon == std::string::npos || !ParseNumber(rest.substr(colon + 1), &port_) || port_ <= 0 ||
        port_ > 65535)
      throw DeviceError(usage);
    host_ = rest.substr(0, colon);
  } else {
    throw DeviceError(usage);
  }
  Connect();
  Initialise();
}

Scip2Laser::~Scip2Laser() {
  try {
    Stop();
  } catch (...) {
  }
  Close();
}

void Scip2Laser::Connect() {
  Close();
  if (is_tcp_) {
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* found = nullptr;
    if (getaddrinfo(host_.c_str(), std::to_string(port_).c_str(), &hints, &found) != 0 || !found)
      throw DeviceError("laser " + spec_ + ": cannot resolve " + host_);
    for (addrinfo* a = found; a != nullptr; a = a->ai_next) {
      const int fd = socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
      if (fd < 0) continue;
      if (connect(fd, a->ai_addr, a->ai_addrlen) == 0) {
        fd_ = fd;
        break;
      }
      ::close(fd);
    }
    freeaddrinfo(found);
    if (fd_ < 0) throw DeviceError("laser " + spec_ + ": cannot connect: " + std::strerror(errno));
  } else {
    fd_ = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) throw DeviceError("laser " + spec_ + ": cannot open: " + std::strerror(errno));
    termios tty{};
    if (tcgetattr(fd_, &tty) == 0) {
      cfmakeraw(&tty);
      cfsetispeed(&tty, BaudConstant(baud_));
      cfsetospeed(&tty, BaudConstant(baud_));
      tty.c_cc[VMIN] = 0;
      tty.c_cc[VTIME] = 0;
      tcsetattr(fd_, TCSANOW, &tty);
      tcflush(fd_, TCIOFLUSH);
    }
  }
  reader_.Clear();
}

void Scip2Laser::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void Scip2Laser::Send(const std::string& command) {
  const std::string line = command + "\n";
  size_t sent = 0;
  while (sent < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + sent, line.size() - sent);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw DeviceError("laser " + spec_ + ": write failed: " + std::strerror(errno));
    sent += static_cast<size_t>(n);
  }
}

std::optional<scip2::Reply> Scip2Laser::Receive(const std::string& echo_prefix, double timeout_s) {
  const Clock::time_point start = Clock::now();
  while (true) {
    if (std::optional<scip2::Reply> reply = reader_.NextFor(echo_prefix)) return reply;
    const double left = timeout_s - SecondsSince(start);
    if (left <= 0) return std::nullopt;
    pollfd p{fd_, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::ceil(left * 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) throw DeviceError("laser " + spec_ + ": poll failed: " + std::strerror(errno));
    if (ready == 0) continue;
    char buffer[4096];
    const ssize_t n = ::read(fd_, buffer, sizeof(buffer));
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) {
      throw DeviceError("laser " + spec_ + ": the device closed (" +
                        (n == 0 ? std::string("end of stream") : std::strerror(errno)) + ")");
    }
    reader_.Append(std::string(buffer, static_cast<size_t>(n)));
  }
}

void Scip2Laser::Reconnect(const std::string& why) {
  const Clock::time_point start = Clock::now();
  std::string last = why;
  while (SecondsSince(start) < options_.reconnect_s) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    try {
      Connect();
      Initialise();
      ++reconnections_;
      return;
    } catch (const DeviceError& error) {
      last = error.what();
      Close();
    }
  }
  throw DeviceError("laser " + spec_ + ": gone for more than " +
                    std::to_string(options_.reconnect_s) + " s (" + last + ")");
}

scip2::Reply Scip2Laser::Exchange(const std::string& command, bool key_value_lines) {
  std::string problem;
  for (int attempt = 0; attempt <= options_.retries; ++attempt) {
    try {
      if (fd_ < 0) Connect();
      Send(command);
      const std::optional<scip2::Reply> reply = Receive(command, options_.timeout_s);
      if (!reply) {
        last_problem_ = "timeout on " + command;
        problem = "no reply to " + command + " within " + std::to_string(options_.timeout_s) + " s";
        continue;
      }
      std::string error;
      if (!scip2::CheckReply(*reply, key_value_lines, &error)) {
        problem = command;
        problem += ": ";
        problem += error;
        last_problem_ = problem;
        ++dropped_replies_;
        continue;
      }
      return *reply;
    } catch (const DeviceError& error) {
      problem = error.what();
      Close();
      throw;
    }
  }
  throw DeviceError("laser " + spec_ + ": " + problem);
}

void Scip2Laser::Initialise() {  // SCIP2.0, VV, II, PP, BM
  // SCIP2.0: a device in SCIP 1.1 answers with a bare status; one already in 2.0 with
  // "0Ee" or similar. Either way the next commands are SCIP 2.0; the reply is not checked.
  Send("SCIP2.0");
  Receive("SCIP2.0", options_.timeout_s);
  std::string error;
  const scip2::Reply vv = Exchange("VV", true);
  version_.clear();
  if (!scip2::ParseKeyValues(vv, &version_, &error))
    throw DeviceError("laser " + spec_ + ": VV: " + error);
  const scip2::Reply ii = Exchange("II", true);
  state_.clear();
  if (!scip2::ParseKeyValues(ii, &state_, &error))
    throw DeviceError("laser " + spec_ + ": II: " + error);
  const scip2::Reply pp = Exchange("PP", true);
  std::map<std::string, std::string> values;
  if (!scip2::ParseKeyValues(pp, &values, &error) ||
      !scip2::ParseParameters(values, &parameters_, &error))
    throw DeviceError("laser " + spec_ + ": " + error);
  const scip2::Reply bm = Exchange("BM", false);
  // 00 on, 02 already on; anything else is the device refusing (e.g. a hardware fault).
  if (bm.status.substr(0, 2) != "00" && bm.status.substr(0, 2) != "02")
    throw DeviceError("laser " + spec_ + ": BM answered status " + bm.status.substr(0, 2));
  laser_on_ = true;
}

LaserGeometry Scip2Laser::Geometry() const {
  LaserGeometry geometry;
  geometry.angle_min = parameters_.StepAngle(parameters_.amin);
  geometry.angle_increment = 2.0 * 3.14159265358979323846 / parameters_.ares;
  geometry.beams = parameters_.amax - parameters_.amin + 1;
  geometry.range_min = parameters_.dmin_mm / 1000.0;
  geometry.range_max = parameters_.dmax_mm / 1000.0;
  return geometry;
}

LaserScanRecord Scip2Laser::ToRecord(const scip2::ScanData& scan) const {
  LaserScanRecord record;
  const int n = static_cast<int>(scan.values.size());
  record.angles.resize(n);
  record.ranges.resize(n);
  record.intensities.resize(n);
  for (int i = 0; i < n; ++i) {
    record.angles[i] = parameters_.StepAngle(parameters_.amin + i);
    const std::uint32_t mm = scan.values[i];
    // Below 20 mm: an error code; outside DMIN-DMAX: not a range the device vouches for.
    if (mm >= 20 && static_cast<int>(mm) >= parameters_.dmin_mm &&
        static_cast<int>(mm) <= parameters_.dmax_mm) {
      record.ranges[i] = mm / 1000.0;
    }
  }
  return record;
}

LaserScanRecord Scip2Laser::Scan() {
  const int width = options_.three_characters ? 3 : 2;
  const std::string command =
      scip2::SingleScanCommand(options_.three_characters, parameters_.amin, parameters_.amax, 1);
  const int expected = parameters_.amax - parameters_.amin + 1;
  std::string problem;
  for (int attempt = 0; attempt <= options_.retries + 2; ++attempt) {
    try {
      if (!laser_on_) {
        Exchange("BM", false);
        laser_on_ = true;
      }
      const scip2::Reply reply = Exchange(command, false);
      if (reply.status.substr(0, 2) != "00") {
        problem = command + " answered status " + reply.status.substr(0, 2);
        continue;
      }
      scip2::ScanData scan;
      if (scip2::ParseScan(reply, width, expected, &scan, &problem)) return ToRecord(scan);
      last_problem_ = problem;
      ++dropped_replies_;
    } catch (const DeviceError& error) {
      Reconnect(error.what());
    }
  }
  throw DeviceError("laser " + spec_ + ": " + problem);
}

std::vector<LaserScanRecord> Scip2Laser::Stream(int count) {
  const int width = options_.three_characters ? 3 : 2;
  const int expected = parameters_.amax - parameters_.amin + 1;
  std::vector<LaserScanRecord> scans;
  int restarts = 0;
  while (static_cast<int>(scans.size()) < count) {
    if (restarts > options_.retries + 2)
      throw DeviceError("laser " + spec_ + ": stream broke off " + std::to_string(restarts) +
                        " times");
    const int wanted = std::min(99, count - static_cast<int>(scans.size()));
    const std::string command = scip2::StreamCommand(options_.three_characters, parameters_.amin,
                                                     parameters_.amax, 1, 0, wanted);
    try {
      const scip2::Reply ack = Exchange(command, false);
      if (ack.status.substr(0, 2) != "00")
        throw DeviceError("laser " + spec_ + ": " + command + " answered status " +
                          ack.status.substr(0, 2));
      // The data replies echo the command with the number of scans still to come.
      const std::string prefix = command.substr(0, command.size() - 2);
      int received = 0;
      while (received < wanted) {
        // A scan takes 100 ms at 600 rpm; allow the timeout on top.
        const std::optional<scip2::Reply> reply = Receive(prefix, options_.timeout_s + 0.2);
        if (!reply) {  // a stall: restart the stream for what is missing
          last_problem_ = "stream " + command + ": no scan within the timeout";
          break;
        }
        scip2::ScanData scan;
        std::string error;
        if (reply->status.substr(0, 2) == "00" && reply->lines.empty()) continue;  // an ack
        if (reply->status.substr(0, 2) != "99" ||
            !scip2::ParseScan(*reply, width, expected, &scan, &error)) {
          last_problem_ = reply->echo + " " + reply->status + ": " + error;
          ++dropped_replies_;
          ++received;  // the device counted it; the stream ends all the same
          continue;
        }
        scans.push_back(ToRecord(scan));
        ++received;
        if (static_cast<int>(scans.size()) == count) break;
      }
      if (static_cast<int>(scans.size()) < count) {
        ++restarts;
        Stop();
      }
    } catch (const DeviceError& error) {
      ++restarts;
      last_problem_ = error.what();
      Reconnect(error.what());
    }
  }
  return scans;
}

void Scip2Laser::Stop() {
  laser_on_ = false;
  if (fd_ < 0) return;
  Send("QT");
  Receive("QT", options_.timeout_s);
  reader_.Clear();
}

}  // namespace lkcalib
