#include "emulators/scip2_emulator.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace lkcalib {
namespace emulators {
namespace {

using Clock = std::chrono::steady_clock;

// The specification's check code: the low 6 bits of the byte sum, plus 0x30.
char Sum(const std::string& text) {
  int sum = 0;
  for (char c : text) sum += static_cast<unsigned char>(c);
  return static_cast<char>(0x30 + (sum & 0x3f));
}

// 6 bits a character, most significant first.
std::string Encode(std::uint32_t value, int width) {
  std::string out(width, '0');
  for (int k = width - 1; k >= 0; --k) {
    out[k] = static_cast<char>(0x30 + (value & 0x3f));
    value >>= 6;
  }
  return out;
}

std::string StatusLine(const std::string& status) { return status + Sum(status) + "\n"; }

std::string KeyValueLine(const std::string& key, const std::string& value) {
  const std::string body = key + ":" + value;
  return body + ";" + Sum(body) + "\n";
}

bool Digits(const std::string& text, size_t from, size_t count, int* value) {
  if (text.size() < from + count) return false;
  int v = 0;
  for (size_t i = from; i < from + count; ++i) {
    if (text[i] < '0' || text[i] > '9') return false;
    v = v * 10 + (text[i] - '0');
  }
  *value = v;
  return true;
}

}  // namespace

Scip2Emulator::Scip2Emulator(Scip2DeviceModel model, std::vector<Scip2Scan> scans,
                             Scip2Faults faults)
    : model_(std::move(model)), scans_(std::move(scans)), faults_(faults) {
  if (scans_.empty()) throw std::invalid_argument("scip2 emulator: expected at least one scan");
}

Scip2Emulator::~Scip2Emulator() { CloseDevice(); }

void Scip2Emulator::OpenPty() {
  is_pty_ = true;
  master_ = posix_openpt(O_RDWR | O_NOCTTY);
  if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0)
    throw std::runtime_error(std::string("scip2 emulator: no pty: ") + std::strerror(errno));
  endpoint_ = ptsname(master_);
  // Raw mode on the slave, and one slave descriptor kept open so that the master does not
  // read EIO between two clients.
  slave_keep_ = open(endpoint_.c_str(), O_RDWR | O_NOCTTY);
  termios tty{};
  if (slave_keep_ >= 0 && tcgetattr(slave_keep_, &tty) == 0) {
    cfmakeraw(&tty);
    tcsetattr(slave_keep_, TCSANOW, &tty);
  }
}

void Scip2Emulator::ListenTcp(int port) {
  is_pty_ = false;
  listener_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int one = 1;
  setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (bind(listener_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 ||
      listen(listener_, 1) != 0)
    throw std::runtime_error(std::string("scip2 emulator: cannot listen: ") + std::strerror(errno));
  socklen_t length = sizeof(address);
  getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &length);
  tcp_port_ = ntohs(address.sin_port);
  endpoint_ = "127.0.0.1:" + std::to_string(tcp_port_);
}

void Scip2Emulator::CloseDevice() {
  for (int* fd : {&client_, &listener_, &slave_keep_, &master_}) {
    if (*fd >= 0) close(*fd);
    *fd = -1;
  }
  stream_.active = false;
  laser_on_ = false;
}

void Scip2Emulator::Write(int fd, const std::string& bytes) {
  size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + sent, bytes.size() - sent);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the client went away; the serve loop notices
    sent += static_cast<size_t>(n);
  }
}

std::string Scip2Emulator::ScanReply(const std::string& echo, const std::string& status, int start,
                                     int end, int cluster, int width) {
  const Scip2Scan& scan = scans_[next_scan_ % scans_.size()];
  ++next_scan_;
  ++scans_served_;
  ++scan_replies_;
  clock_ms_ = (clock_ms_ + 100) & 0xffffff;
  std::string data;
  for (int step = start; step <= end; step += cluster) {
    // A cluster reports its smallest valid value (error codes only when all are).
    std::uint32_t value = 0;
    bool found = false;
    for (int k = step; k < step + cluster && k <= end; ++k) {
      const int i = k - model_.amin;
      const std::uint32_t v = i >= 0 && i < static_cast<int>(scan.size()) ? scan[i] : 0;
      if (v >= 20 && (!found || v < value)) {
        value = v;
        found = true;
      } else if (!found) {
        value = v;
      }
    }
    if (width == 2 && value > 4095) value = 4095;
    data += Encode(value, width);
  }
  std::string out = echo + "\n" + StatusLine(status);
  const std::string stamp = Encode(clock_ms_, 4);
  out += stamp + Sum(stamp) + "\n";
  std::vector<std::string> lines;
  for (size_t i = 0; i < data.size(); i += 64) {
    const std::string chunk = data.substr(i, 64);
    lines.push_back(chunk + Sum(chunk) + "\n");
  }
  const int n = scan_replies_;
  if (faults_.corrupt_checksum_every > 0 && n % faults_.corrupt_checksum_every == 0 &&
      !lines.empty()) {
    std::string& line = lines[lines.size() / 2];
    char& check = line[line.size() - 2];
    check = static_cast<char>(check == '0' ? '1' : '0');
  }
  for (const std::string& line : lines) out += line;
  out += "\n";
  if (faults_.truncate_every > 0 && n % faults_.truncate_every == 0) {
    out = out.substr(0, out.size() / 2) + "\n\n";  // cut mid-line, then the end of a block
  }
  if (faults_.garbage_every > 0 && n % faults_.garbage_every == 0) {
    out = std::string("\x01\xfe\x7fgarbage?\x03", 11) + out;
  }
  return out;
}

std::string Scip2Emulator::Answer(const std::string& command) {
  const std::string head = command.substr(0, 2);
  if (command == "SCIP2.0") return command + "\n0\n\n";  // as a device in SCIP 1.1 mode
  if (command == "VV") {
    return command + "\n" + StatusLine("00") + KeyValueLine("VEND", "Hokuyo Automatic Co.,Ltd.") +
           KeyValueLine("PROD", "SOKUIKI Sensor " + model_.model.substr(0, 8)) +
           KeyValueLine("FIRM", "3.4.03(17/Dec./2012)") + KeyValueLine("PROT", "SCIP 2.0") +
           KeyValueLine("SERI", model_.serial) + "\n";
  }
  if (command == "PP") {
    return command + "\n" + StatusLine("00") + KeyValueLine("MODL", model_.model) +
           KeyValueLine("DMIN", std::to_string(model_.dmin)) +
           KeyValueLine("DMAX", std::to_string(model_.dmax)) +
           KeyValueLine("ARES", std::to_string(model_.ares)) +
           KeyValueLine("AMIN", std::to_string(model_.amin)) +
           KeyValueLine("AMAX", std::to_string(model_.amax)) +
           KeyValueLine("AFRT", std::to_string(model_.afrt)) +
           KeyValueLine("SCAN", std::to_string(model_.scan_rpm)) + "\n";
  }
  if (command == "II") {
    return command + "\n" + StatusLine("00") + KeyValueLine("MODL", model_.model) +
           KeyValueLine("LASR", laser_on_ ? "ON" : "OFF") +
           KeyValueLine("SCSP", std::to_string(model_.scan_rpm)) +
           KeyValueLine("MESM", "Measuring by Normal Mode") + KeyValueLine("SBPS", "USB only") +
           KeyValueLine("TIME", Encode(clock_ms_, 4)) + KeyValueLine("STAT", "Sensor works well.") +
           "\n";
  }
  if (command == "BM") {
    const std::string status = laser_on_ ? "02" : "00";
    laser_on_ = true;
    return command + "\n" + StatusLine(status) + "\n";
  }
  if (command == "QT") {
    laser_on_ = false;
    stream_.active = false;
    return command + "\n" + StatusLine("00") + "\n";
  }
  int start = 0, end = 0, cluster = 0;
  const bool scan_command = head == "GD" || head == "GS" || head == "MD" || head == "MS";
  if (scan_command) {
    const bool single = head[0] == 'G';
    const size_t length = single ? 12 : 15;
    if (command.size() != length || !Digits(command, 2, 4, &start) ||
        !Digits(command, 6, 4, &end) || !Digits(command, 10, 2, &cluster)) {
      return command + "\n" + StatusLine("02") + "\n";  // the spec's "bad parameter"-like code
    }
    if (start < model_.amin || end > model_.amax || start > end) {
      return command + "\n" + StatusLine("04") + "\n";
    }
    if (cluster == 0) cluster = 1;
    const int width = head[1] == 'D' ? 3 : 2;
    if (single) {
      if (!laser_on_) return command + "\n" + StatusLine("10") + "\n";  // laser off
      return ScanReply(command, "00", start, end, cluster, width);
    }
    int interval = 0, count = 0;
    Digits(command, 12, 1, &interval);
    if (!Digits(command, 13, 2, &count)) return command + "\n" + StatusLine("02") + "\n";
    laser_on_ = true;
    stream_ = Stream{true, command.substr(0, 13), start, end, cluster, width, count, count == 0};
    return command + "\n" + StatusLine("00") + "\n";
  }
  return command + "\n" + StatusLine("0E") + "\n";  // an unknown command
}

void Scip2Emulator::Serve(const std::atomic<bool>& stop,
                          const std::function<void(const std::string&)>& on_endpoint) {
  std::string pending;
  Clock::time_point next_stream_scan = Clock::now();
  while (!stop.load()) {
    int fd = is_pty_ ? master_ : client_;
    if (!is_pty_ && client_ < 0) {
      pollfd p{listener_, POLLIN, 0};
      if (poll(&p, 1, 50) > 0) {
        client_ = accept4(listener_, nullptr, nullptr, SOCK_CLOEXEC);
        pending.clear();
      }
      continue;
    }
    pollfd p{fd, POLLIN, 0};
    const int ready = poll(&p, 1, 20);
    if (ready > 0) {
      char buffer[1024];
      const ssize_t n = read(fd, buffer, sizeof(buffer));
      if (n <= 0) {
        if (!is_pty_) {  // the client left; wait for the next
          close(client_);
          client_ = -1;
          stream_.active = false;
        }
        continue;
      }
      pending.append(buffer, static_cast<size_t>(n));
    }
    size_t newline;
    while ((newline = pending.find_first_of("\n\r")) != std::string::npos) {
      std::string command = pending.substr(0, newline);
      pending.erase(0, newline + 1);
      if (command.empty()) continue;
      ++commands_;
      if (faults_.stall_on_command > 0 && commands_ == faults_.stall_on_command) {
        std::this_thread::sleep_for(std::chrono::duration<double>(faults_.stall_s));
        continue;  // the command is lost, as if the device had hung
      }
      Write(fd, Answer(command));
      next_stream_scan = Clock::now();
    }
    if (stream_.active && Clock::now() >= next_stream_scan) {
      const int remaining = stream_.endless ? 0 : stream_.remaining - 1;
      char count[4];
      std::snprintf(count, sizeof(count), "%02d", remaining);
      Write(fd, ScanReply(stream_.command + count, "99", stream_.start, stream_.end,
                          stream_.cluster, stream_.width));
      next_stream_scan += std::chrono::milliseconds(60000 / model_.scan_rpm);
      if (!stream_.endless && --stream_.remaining <= 0) stream_.active = false;
    }
    if (faults_.vanish_after_scans > 0 && scans_served_ >= faults_.vanish_after_scans) {
      faults_.vanish_after_scans = 0;  // once
      const bool pty = is_pty_;
      CloseDevice();
      const Clock::time_point back =
          Clock::now() + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(faults_.vanish_s));
      while (Clock::now() < back && !stop.load())
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (pty) {
        OpenPty();
      } else {
        ListenTcp(tcp_port_);
      }
      pending.clear();
      if (on_endpoint) on_endpoint(endpoint_);
    }
  }
}

}  // namespace emulators
}  // namespace lkcalib
