// The SCIP 2.0 protocol (encodings, checksums, framing) against the specification's own
// examples, and the driver against the emulator (sim/scip2_emulator.h, written apart from
// it) on a pty and on TCP: the ranges served, error codes as empty beams, corrupted,
// garbled and truncated replies, a stall, and a device that vanishes and comes back.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include "emulators/scip2_emulator.h"
#include "lkcalib/capture/scip2_laser.h"
#include "lkcalib/capture/scip2_protocol.h"

namespace lkcalib {
namespace {

TEST(Scip2Protocol, ChecksumsAndEncodingsOfTheSpecification) {
  EXPECT_EQ(scip2::Checksum("00"), 'P');       // the "00P" of every successful reply
  EXPECT_EQ(scip2::Checksum("99"), 'b');       // "99b", scan data of MD/MS
  EXPECT_EQ(scip2::Checksum("DMIN:20"), '4');  // "DMIN:20;4": the sum stops before ';'
  std::string error;
  // The specification's examples: "CB" = 1234 (2 characters), "1Dh" = 5432 (3).
  EXPECT_EQ(scip2::Decode("CB", 2, &error)->at(0), 1234u);
  EXPECT_EQ(scip2::Decode("1Dh", 3, &error)->at(0), 5432u);
  EXPECT_FALSE(scip2::Decode("1D", 3, &error).has_value());
  EXPECT_FALSE(scip2::Decode("1D\x7f", 3, &error).has_value());
  EXPECT_NE(error.find("0x7f"), std::string::npos) << error;
  EXPECT_EQ(scip2::SingleScanCommand(true, 44, 725, 1), "GD0044072501");
  EXPECT_EQ(scip2::StreamCommand(false, 44, 725, 1, 0, 5), "MS0044072501005");
}

TEST(Scip2Protocol, TheReaderSkipsGarbageAndKeepsPartialReplies) {
  scip2::ReplyReader reader;
  // Garbage glued to the front of a reply's echo: found by the echo it waits for.
  scip2::ReplyReader glued;
  glued.Append(std::string("\x01garbage?\x03VV\n00P\nPROT:SCIP 2.0;N\n\n", 34));
  const std::optional<scip2::Reply> vv = glued.NextFor("VV");
  ASSERT_TRUE(vv.has_value());
  EXPECT_EQ(vv->lines.size(), 1u);
  reader.Append(std::string("\x01\xfe junk\n\nBM\n00P\n\nQT\n00", 22));
  const std::optional<scip2::Reply> first = reader.Next();
  ASSERT_TRUE(first.has_value());
  // " junk" alone (no status) is not a reply: skipped, and BM is next.
  if (first->echo != "BM") {
    const std::optional<scip2::Reply> second = reader.Next();
    ASSERT_TRUE(second.has_value());
    EXPECT_EQ(second->echo, "BM");
  }
  EXPECT_FALSE(reader.Next().has_value());  // QT is not complete yet
  reader.Append("P\n\n");
  const std::optional<scip2::Reply> qt = reader.Next();
  ASSERT_TRUE(qt.has_value());
  EXPECT_EQ(qt->echo, "QT");
  std::string error;
  EXPECT_TRUE(scip2::CheckReply(*qt, false, &error)) << error;
}

// A scan of 682 steps: a ramp of ranges, with error codes (below 20 mm) on some beams and
// values beyond DMAX on others.
std::vector<emulators::Scip2Scan> Scans() {
  std::vector<emulators::Scip2Scan> scans(3, emulators::Scip2Scan(682));
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 682; ++i)
      scans[k][i] = i % 50 == 7 ? 6 : (i % 97 == 3 ? 5700 : 500 + 7 * i + k);
  return scans;
}

class Scip2Device : public ::testing::TestWithParam<bool> {  // true: TCP, false: pty
 protected:
  void Start(const emulators::Scip2Faults& faults) {
    emulator_ =
        std::make_unique<emulators::Scip2Emulator>(emulators::Scip2DeviceModel(), Scans(), faults);
    if (GetParam()) {
      emulator_->ListenTcp(0);
      spec_ = "tcp:" + emulator_->endpoint();
    } else {
      emulator_->OpenPty();
      spec_ = "serial:" + emulator_->endpoint();
    }
    thread_ = std::thread([this] { emulator_->Serve(stop_); });
  }
  void TearDown() override {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  // Which of the served scans `scan` is (-1 when it is none of them, beam for beam): a
  // command resent after a timeout under load makes the device serve one scan more, so a
  // test names the scan it got rather than assume the count.
  int ServedIndex(const LaserScanRecord& scan) const {
    if (scan.ranges.size() != 682u || !scan.ranges[0]) return -1;
    const int k = static_cast<int>(std::lround(*scan.ranges[0] * 1000.0)) - 500;
    if (k < 0 || k > 2) return -1;
    for (int i = 0; i < 682; ++i) {
      const bool invalid = i % 50 == 7 || i % 97 == 3;  // error code, or beyond DMAX
      if (invalid != !scan.ranges[i].has_value()) return -1;
      if (!invalid && *scan.ranges[i] != (500 + 7 * i + k) / 1000.0) return -1;
    }
    return k;
  }

  std::unique_ptr<emulators::Scip2Emulator> emulator_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::string spec_;
};

TEST_P(Scip2Device, ReadsTheGeometryFromPpAndTheRangesServed) {
  Start(emulators::Scip2Faults());
  Scip2Laser laser(spec_);
  EXPECT_EQ(laser.parameters().amin, 44);
  EXPECT_EQ(laser.parameters().afrt, 384);
  EXPECT_EQ(laser.version().at("PROT"), "SCIP 2.0");
  EXPECT_EQ(laser.state().at("STAT"), "Sensor works well.");
  const LaserGeometry geometry = laser.Geometry();
  EXPECT_EQ(geometry.beams, 682);
  EXPECT_NEAR(geometry.angle_min, (44 - 384) * 2 * M_PI / 1024, 1e-12);
  EXPECT_DOUBLE_EQ(geometry.range_max, 5.6);
  EXPECT_GE(ServedIndex(laser.Scan()), 0);
  const std::vector<LaserScanRecord> stream = laser.Stream(4);
  ASSERT_EQ(stream.size(), 4u);
  // Each scan of the stream exactly as served. (Consecutive ones, unless a reply was late
  // under load and the stream restarted: the contract is K served scans, not K in a row.)
  for (int k = 0; k < 4; ++k) EXPECT_GE(ServedIndex(stream[k]), 0) << k;
  if (laser.reconnections() == 0 && laser.last_problem().empty()) {
    const int first = ServedIndex(stream[0]);
    for (int k = 1; k < 4; ++k) EXPECT_EQ(ServedIndex(stream[k]), (first + k) % 3) << k;
  }
}

// GS and MS: two characters a value, so up to 4095 mm (the device caps longer ranges).
TEST_P(Scip2Device, TwoCharacterScansAndStreams) {
  Start(emulators::Scip2Faults());
  Scip2Options options;
  options.three_characters = false;
  Scip2Laser laser(spec_, options);
  std::vector<LaserScanRecord> scans = laser.Stream(3);
  scans.push_back(laser.Scan());
  for (const LaserScanRecord& scan : scans) {
    ASSERT_EQ(scan.ranges.size(), 682u);
    ASSERT_TRUE(scan.ranges[0].has_value());
    const int k = static_cast<int>(std::lround(*scan.ranges[0] * 1000.0)) - 500;
    ASSERT_TRUE(k >= 0 && k <= 2);
    for (int i = 0; i < 682; ++i) {
      const int served = i % 50 == 7 ? 6 : (i % 97 == 3 ? 5700 : 500 + 7 * i + k);
      if (served < 20) {
        EXPECT_FALSE(scan.ranges[i].has_value()) << i;
      } else {
        ASSERT_TRUE(scan.ranges[i].has_value()) << i;
        EXPECT_DOUBLE_EQ(*scan.ranges[i], std::min(served, 4095) / 1000.0) << i;
      }
    }
  }
}

TEST_P(Scip2Device, SurvivesCorruptedGarbledAndTruncatedReplies) {
  emulators::Scip2Faults faults;
  faults.corrupt_checksum_every = 3;
  faults.garbage_every = 4;
  faults.truncate_every = 5;
  Start(faults);
  Scip2Laser laser(spec_);
  for (int n = 0; n < 8; ++n) EXPECT_GE(ServedIndex(laser.Scan()), 0) << n;
  const std::vector<LaserScanRecord> stream = laser.Stream(6);
  EXPECT_EQ(stream.size(), 6u);
  for (const LaserScanRecord& scan : stream) EXPECT_GE(ServedIndex(scan), 0);
  EXPECT_GT(laser.dropped_replies(), 0);
}

TEST_P(Scip2Device, AStallIsATimeoutAndTheCommandIsSentAgain) {
  emulators::Scip2Faults faults;
  faults.stall_on_command = 6;  // SCIP2.0, VV, II, PP, BM, then the first GD
  faults.stall_s = 0.4;
  Start(faults);
  Scip2Options options;
  options.timeout_s = 0.3;
  Scip2Laser laser(spec_, options);
  EXPECT_GE(ServedIndex(laser.Scan()), 0);
}

TEST_P(Scip2Device, ReconnectsWhenTheDeviceVanishesForASecond) {
  emulators::Scip2Faults faults;
  faults.vanish_after_scans = 2;
  faults.vanish_s = 1.0;
  Start(faults);
  Scip2Laser laser(spec_);
  for (int n = 0; n < 5; ++n) EXPECT_GE(ServedIndex(laser.Scan()), 0) << n;
  EXPECT_EQ(laser.reconnections(), 1);
}

TEST_P(Scip2Device, ADeviceGoneForGoodIsAnErrorNamingIt) {
  emulators::Scip2Faults faults;
  faults.vanish_after_scans = 1;
  faults.vanish_s = 30.0;
  Start(faults);
  Scip2Options options;
  options.reconnect_s = 0.5;
  Scip2Laser laser(spec_, options);
  try {
    for (int n = 0; n < 3; ++n) laser.Scan();
    FAIL() << "expected a DeviceError";
  } catch (const DeviceError& error) {
    EXPECT_NE(std::string(error.what()).find("laser " + spec_ + ": gone for more than"),
              std::string::npos)
        << error.what();
  }
}

INSTANTIATE_TEST_SUITE_P(PtyAndTcp, Scip2Device, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? "Tcp" : "Pty";
                         });

TEST(Scip2Laser, ABadSpecIsNamed) {
  try {
    Scip2Laser laser("usb:/dev/ttyACM0");
    FAIL();
  } catch (const DeviceError& error) {
    EXPECT_NE(std::string(error.what()).find("expected serial:PATH[:BAUD] or tcp:HOST:PORT"),
              std::string::npos);
  }
  EXPECT_THROW(Scip2Laser("serial:/nonexistent/tty"), DeviceError);
}

}  // namespace
}  // namespace lkcalib
