// lkcalib-fakenect-dump: a dataset's raw 11-bit disparity frames (`depth_raw`, written by
// `lkcalib simulate` with write_raw_disparity) as a dump Debian's fakenect replays
// (libfreenect-bin: `fakenect DUMP program ...`), so that a libfreenect program reads the
// simulated frames through the real API. The layout fakenect reads: INDEX.txt lists one
// file a line, `d-SECONDS-TIMESTAMP.pgm` for depth (a one-line "P5 640 480 65535" header,
// then the frame as native little-endian 16-bit values, which fakenect copies as they are)
// and `a-SECONDS-TIMESTAMP.dump` for the 12-byte freenect_raw_tilt_state (accelerometer x,
// y, z as int16, tilt angle int8, a padding byte, tilt status int32), each before its frame.
// Frames are `--period` seconds apart; fakenect sleeps to match. Each PGM ends in one NUL
// byte past the frame (see below).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "lkcalib/common/error.h"
#include "lkcalib/io/dataset.h"

int main(int argc, char** argv) {
  CLI::App app{"Write a fakenect dump of a dataset's raw Kinect disparity frames"};
  std::string dataset_folder, out;
  double period = 0.1;
  std::vector<int> accelerometer = {0, 819, 0};  // counts (819 a g): a level Kinect
  app.add_option("--dataset", dataset_folder, "Dataset with depth_raw frames")->required();
  app.add_option("--out", out, "Dump folder to create")->required();
  app.add_option("--period", period, "Seconds between frames")->capture_default_str();
  app.add_option("--accelerometer", accelerometer, "Accelerometer counts x y z")
      ->expected(3)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const lkcalib::Dataset dataset = lkcalib::ReadDataset(dataset_folder);
    std::filesystem::create_directories(out);
    std::ofstream index(std::filesystem::path(out) / "INDEX.txt");
    int frames = 0;
    for (size_t j = 0; j < dataset.poses.size(); ++j) {
      const lkcalib::DatasetPose& pose = dataset.poses[j];
      const lkcalib::DatasetStream* depth = dataset.Find(lkcalib::StreamKind::kDepth);
      const auto raw_file = depth ? pose.raw.find(depth->name) : pose.raw.end();
      if (raw_file == pose.raw.end()) continue;
      const std::string path = dataset.Path(raw_file->second);
      const lkcalib::DepthImage raw = lkcalib::ReadDepthPng(path, depth->depth);
      if (raw.width != 640 || raw.height != 480)
        throw lkcalib::InputError(path + ": expected 640 x 480");
      std::ostringstream time;
      time << std::fixed << std::setprecision(6) << 1.0 + period * frames;
      const std::string stamp = std::to_string(1000 + 33 * frames);
      // The tilt state first: the recorder reads it after the frame that follows.
      unsigned char state[12] = {0};
      for (int k = 0; k < 3; ++k) {
        const std::int16_t value = static_cast<std::int16_t>(accelerometer[k]);
        std::memcpy(state + 2 * k, &value, 2);
      }
      const std::string accel_name = "a-" + time.str() + "-" + stamp + ".dump";
      std::ofstream(std::filesystem::path(out) / accel_name, std::ios::binary)
          .write(reinterpret_cast<const char*>(state), sizeof(state));
      const std::string depth_name = "d-" + time.str() + "-" + stamp + ".pgm";
      std::ofstream pgm(std::filesystem::path(out) / depth_name, std::ios::binary);
      pgm << "P5 640 480 65535\n";
      pgm.write(reinterpret_cast<const char*>(raw.values.data()),
                static_cast<std::streamsize>(raw.values.size() * 2));  // little-endian here
      // One NUL after the frame (fakenect copies the frame's bytes only, so it is ignored):
      // fakenect finds the header's end with strchr on the file's bytes, which are not a C
      // string; without a NUL inside them a strict reader (AddressSanitizer's
      // strict_string_checks) reads past the buffer.
      pgm.put('\0');
      index << accel_name << "\n" << depth_name << "\n";
      ++frames;
    }
    if (frames == 0)
      throw lkcalib::InputError(dataset_folder + ": poses: no depth_raw frame to dump");
    std::cout << "wrote " << out << " (" << frames << " frames)\n";
    return 0;
  } catch (const lkcalib::InputError& error) {
    std::cerr << "lkcalib-fakenect-dump: " << error.what() << "\n";
    return 2;
  }
}
