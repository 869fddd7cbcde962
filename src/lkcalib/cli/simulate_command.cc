// `lkcalib simulate --config experiments/sim/<name>.yaml --out DIR`: a simulated capture
// written as an lkcalib-dataset/2 folder (sim/simulator.h).
#include <iostream>
#include <memory>

#include "lkcalib/cli/commands.h"
#include "sim/simulator.h"

namespace lkcalib {

CommandRunner AddSimulateCommand(CLI::App* app) {
  struct Args {
    std::string config;
    std::string out;
    int threads = 0;
  };
  auto args = std::make_shared<Args>();
  app->add_option("--config", args->config, "Simulation config (lkcalib-sim/1 YAML)")->required();
  app->add_option("--out", args->out, "Dataset folder to write")->required();
  app->add_option("--threads", args->threads, "Override the config's thread count (same output)");
  return [args] {
    sim::SimulationConfig config = sim::ReadSimulationConfig(args->config);
    if (args->threads > 0) config.threads = args->threads;
    sim::Simulate(config, args->out);
    std::cout << "wrote " << args->out << "/dataset.yaml (" << config.poses << " poses, target "
              << config.target.pattern << ")\n";
    return 0;
  };
}

}  // namespace lkcalib
