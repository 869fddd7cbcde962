#include "lkcalib/capture/freenect_kinect.h"

#include <libfreenect.h>

#include <chrono>
#include <cmath>
#include <cstring>

namespace lkcalib {

struct FreenectKinect::State {
  freenect_context* context = nullptr;
  freenect_device* device = nullptr;
  bool depth_started = false;
  std::vector<std::uint16_t> latest;
  std::uint32_t timestamp = 0;
  int frames = 0;  // frames received so far
};

namespace {

void OnDepth(freenect_device* device, void* data, std::uint32_t timestamp) {
  auto* state = static_cast<FreenectKinect::State*>(freenect_get_user(device));
  const auto* values = static_cast<const std::uint16_t*>(data);
  state->latest.assign(values, values + static_cast<std::ptrdiff_t>(640) * 480);
  state->timestamp = timestamp;
  ++state->frames;
}

}  // namespace

std::vector<std::uint16_t> RawToDepth(const std::vector<std::uint16_t>& raw,
                                      const DepthIntrinsics& k) {
  std::vector<std::uint16_t> depth(raw.size(), 0);
  const double numerator = 8.0 * k.fx * k.baseline;
  for (size_t i = 0; i < raw.size(); ++i) {
    const int r = raw[i] & 0x7ff;
    if (r >= 2047) continue;
    const double disparity = k.raw_offset - r;
    if (!(disparity > 0)) continue;
    const double value = numerator / disparity / k.depth_scale;
    if (value < 1.0 || value > 65535.0) continue;
    depth[i] = static_cast<std::uint16_t>(std::lround(value));
  }
  return depth;
}

FreenectKinect::FreenectKinect(const std::string& spec) : spec_(spec), state_(new State) {
  int index = 0;
  if (spec != "freenect") {
    if (spec.rfind("freenect:", 0) != 0 || spec.size() == 9 ||
        spec.find_first_not_of("0123456789", 9) != std::string::npos) {
      throw DeviceError("kinect " + spec + ": expected freenect or freenect:INDEX");
    }
    index = std::stoi(spec.substr(9));
  }
  if (freenect_init(&state_->context, nullptr) < 0 || state_->context == nullptr)
    throw DeviceError("kinect " + spec + ": freenect_init failed (libusb)");
  freenect_set_log_level(state_->context, FREENECT_LOG_ERROR);
  freenect_select_subdevices(state_->context, static_cast<freenect_device_flags>(
                                                  FREENECT_DEVICE_MOTOR | FREENECT_DEVICE_CAMERA));
  const int devices = freenect_num_devices(state_->context);
  if (devices <= index) {
    freenect_shutdown(state_->context);
    state_->context = nullptr;
    throw DeviceError("kinect " + spec + ": " + std::to_string(devices) +
                      " Kinect(s) found, none at index " + std::to_string(index) +
                      " (plugged in? udev rule? README, \"Record\")");
  }
  if (freenect_open_device(state_->context, &state_->device, index) < 0) {
    freenect_shutdown(state_->context);
    state_->context = nullptr;
    throw DeviceError("kinect " + spec + ": cannot open the device (permissions? README)");
  }
  freenect_set_user(state_->device, state_.get());
  freenect_set_depth_callback(state_->device, OnDepth);
  if (freenect_set_depth_mode(state_->device, freenect_find_depth_mode(FREENECT_RESOLUTION_MEDIUM,
                                                                       FREENECT_DEPTH_11BIT)) < 0 ||
      freenect_start_depth(state_->device) < 0) {
    throw DeviceError("kinect " + spec + ": cannot start the 11-bit depth stream");
  }
  state_->depth_started = true;
}

FreenectKinect::~FreenectKinect() {
  if (state_->device) {
    if (state_->depth_started) freenect_stop_depth(state_->device);
    freenect_close_device(state_->device);
  }
  if (state_->context) freenect_shutdown(state_->context);
}

KinectFrame FreenectKinect::Grab(double timeout_s) {
  const int before = state_->frames;
  const auto start = std::chrono::steady_clock::now();
  while (state_->frames == before) {
    if (freenect_process_events(state_->context) < 0) {
      throw DeviceError("kinect " + spec_ +
                        ": freenect_process_events failed: no more frames (device gone, or "
                        "the end of a replay)");
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
        timeout_s) {
      throw DeviceError("kinect " + spec_ + ": no depth frame within " + std::to_string(timeout_s) +
                        " s");
    }
  }
  KinectFrame frame;
  frame.raw = state_->latest;
  frame.timestamp = state_->timestamp;
  freenect_update_tilt_state(state_->device);
  freenect_raw_tilt_state* tilt = freenect_get_tilt_state(state_->device);
  if (tilt) {
    freenect_get_mks_accel(tilt, &frame.accelerometer[0], &frame.accelerometer[1],
                           &frame.accelerometer[2]);
  }
  return frame;
}

}  // namespace lkcalib
