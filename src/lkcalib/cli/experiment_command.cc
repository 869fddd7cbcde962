// `lkcalib experiment CONFIG --out DIR`: the paper's results from one config
// (experiments/paper.yaml); the work is experiment/experiment.h.
#include <iostream>
#include <memory>

#include "lkcalib/cli/commands.h"
#include "lkcalib/experiment/experiment.h"

namespace lkcalib {

CommandRunner AddExperimentCommand(CLI::App* app) {
  struct Args {
    std::string config;
    std::string out;
  };
  auto args = std::make_shared<Args>();
  app->add_option("config", args->config,
                  "Experiment config (lkcalib-experiment/1), e.g. experiments/paper.yaml")
      ->required();
  app->add_option("--out", args->out, "Folder for the results")->required();
  return [args] {
    const ExperimentSummary summary = RunExperiment(args->config, args->out);
    std::cout << summary.table1_md << "wrote " << args->out << "\n";
    return 0;
  };
}

}  // namespace lkcalib
