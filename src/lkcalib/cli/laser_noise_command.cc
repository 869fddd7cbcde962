// `lkcalib laser-noise --dataset DIR [--pose N] [--scans FIRST:LAST] [--out DIR]`
// (pipeline/laser_noise_dataset.h): a laser's random range error, per beam and by range,
// from a static pose's every scan.
#include <iostream>
#include <memory>

#include "lkcalib/cli/commands.h"
#include "lkcalib/common/error.h"
#include "lkcalib/pipeline/laser_noise_dataset.h"

namespace lkcalib {

CommandRunner AddLaserNoiseCommand(CLI::App* app) {
  struct Args {
    std::string dataset, scans, out;
    int pose = 0;
    LaserNoiseOptions options;
  };
  auto args = std::make_shared<Args>();
  app->add_option("--dataset", args->dataset, "Dataset folder of a static laser recording")
      ->required();
  app->add_option("--pose", args->pose, "Its pose whose scans to use")->capture_default_str();
  app->add_option("--scans", args->scans,
                  "The static span FIRST:LAST (scan indexes, inclusive); default: found from "
                  "the scan-to-scan change");
  app->add_option("--motion-factor", args->options.motion_factor,
                  "A found span ends where the scan-to-scan change exceeds this x its median")
      ->capture_default_str();
  app->add_option("--jump", args->options.jump,
                  "Beams beside a range jump of more than this (m) are left out (edges)")
      ->capture_default_str();
  app->add_option("--out", args->out, "Folder for beams.csv, ranges.csv, motion.csv");
  return [args] {
    if (!args->scans.empty()) {
      const size_t colon = args->scans.find(':');
      try {
        if (colon == std::string::npos) throw std::invalid_argument("no colon");
        size_t used = 0;
        args->options.first_scan = std::stoi(args->scans.substr(0, colon), &used);
        const std::string last = args->scans.substr(colon + 1);
        args->options.last_scan = std::stoi(last, &used);
        if (used != last.size() || args->options.last_scan < args->options.first_scan)
          throw std::invalid_argument("order");
      } catch (const std::exception&) {
        throw InputError("--scans: expected FIRST:LAST, 0 <= FIRST <= LAST, got '" + args->scans +
                         "'");
      }
    }
    MeasureDatasetLaserNoise(args->dataset, args->pose, args->options, args->out, std::cout);
    return 0;
  };
}

}  // namespace lkcalib
