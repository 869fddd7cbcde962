// A Kinect v1 through libfreenect's asynchronous API (Debian libfreenect-dev): 640 x 480
// depth frames as 11-bit raw disparity (FREENECT_DEPTH_11BIT, the only format Debian's
// fakenect replays), and the accelerometer (the gravity's direction) of the motor
// subdevice. The raw values are converted to metres with the dataset's depth model, the
// one the simulator writes: z = 8 fx baseline / (raw_offset - raw), 2047 invalid.
//
// Each Grab runs freenect_process_events until a new depth frame has arrived. When the
// device stops giving frames (unplugged, or a fakenect replay at its end, where
// freenect_process_events returns -1) Grab throws DeviceError: the caller stops cleanly.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lkcalib/capture/scip2_laser.h"  // DeviceError
#include "lkcalib/sensor/depth_image.h"

namespace lkcalib {

struct KinectFrame {
  std::vector<std::uint16_t> raw;         // 11-bit disparity, row-major, 2047 = no depth
  std::uint32_t timestamp = 0;            // the device's
  std::array<double, 3> accelerometer{};  // m/s^2, libfreenect's axes
};

// The raw-to-metres model in depth-image units (depth_scale): 0 where invalid.
std::vector<std::uint16_t> RawToDepth(const std::vector<std::uint16_t>& raw,
                                      const DepthIntrinsics& intrinsics);

class FreenectKinect {
 public:
  // `spec`: "freenect" or "freenect:INDEX". Throws DeviceError.
  explicit FreenectKinect(const std::string& spec);
  ~FreenectKinect();
  FreenectKinect(const FreenectKinect&) = delete;
  FreenectKinect& operator=(const FreenectKinect&) = delete;

  const std::string& spec() const { return spec_; }
  // The next depth frame (waits at most `timeout_s`).
  KinectFrame Grab(double timeout_s = 5.0);

  struct State;  // libfreenect's context and device, hidden from the header

 private:
  std::string spec_;
  std::unique_ptr<State> state_;
};

}  // namespace lkcalib
