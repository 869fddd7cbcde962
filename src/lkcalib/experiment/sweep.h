// Monte-Carlo sweeps (`lkcalib sweep`, format lkcalib-sweep/1, experiments/sweeps/): a
// base (a sim config with overlays, or the analytic generator of `lkcalib generate`), one
// or more factors (dotted keys of the base and their values; a grid when there are
// several), trials per setting, methods and a seed. Each trial (trial.h) is committed to
// SQLite at once, one transaction a trial, so a killed sweep loses nothing and --resume
// skips what is done; every trial's seed derives from the config seed, the setting and
// the trial index only, so the files are the same on any thread count, in one process or
// in shards (`lkcalib sweep-merge`), killed and resumed or not.
#pragma once

#include <string>
#include <vector>

#include "lkcalib/experiment/sweep_config.h"

namespace lkcalib {

struct SweepOptions {
  int threads = 1;
  int shard = 0, shards = 1;  // this process runs the trials g with g % shards == shard
  bool resume = false;
};

struct SweepRun {
  int total = 0;    // trials of this shard
  int skipped = 0;  // already in the store (--resume)
  int ran = 0;
};

// Runs the sweep into `out` (trials.sqlite, trials.csv, summary.csv, timing.csv, run.yaml).
SweepRun RunSweep(const std::string& config_path, const std::string& out,
                  const SweepOptions& options);

// The union of shard folders into `out`: the files an unsharded run writes. InputError
// when the shards come from different configs or trials are missing.
void MergeSweeps(const std::vector<std::string>& shard_folders, const std::string& out);

}  // namespace lkcalib
