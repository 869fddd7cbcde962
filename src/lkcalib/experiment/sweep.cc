#include "lkcalib/experiment/sweep.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "lkcalib/calib/registry.h"
#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/eval/findings.h"
#include "lkcalib/experiment/config.h"
#include "lkcalib/experiment/sweep_outputs.h"
#include "lkcalib/experiment/sweep_store.h"
#include "lkcalib/experiment/trial.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;

// The results folder, created when missing; InputError naming it when it cannot be.
fs::path CreateResultsFolder(const std::string& out_folder) {
  const fs::path out(out_folder);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError(out_folder + ": cannot create the results folder: " + ec.message());
  return out;
}

// The paper's crenels (Figure 4): the calibration error a finding compares with.
constexpr double kCrenelMm = 57.6;

std::vector<MethodErrors> ErrorsOf(const TrialOutcome& outcome) {
  std::vector<MethodErrors> errors;
  for (const MethodTrial& m : outcome.methods) {
    // The paper's findings are about the paper's methods.
    const SolverSpec* spec = FindSolver(m.method);
    if (spec != nullptr && spec->needs_depth_camera) continue;
    if (!m.ok) return {};  // a finding needs every method's sample
    errors.push_back({m.method, m.orthogonal_errors, m.beam_errors});
  }
  return errors;
}

// Every finding of the paper in one paired trial (eval/findings.h for the first three).
std::vector<std::pair<std::string, bool>> PairedFindings(const SweepConfig& config,
                                                         const TrialOutcome& first,
                                                         const TrialOutcome& second) {
  const std::vector<MethodErrors> a = ErrorsOf(first), b = ErrorsOf(second);
  std::vector<std::pair<std::string, bool>> findings;
  findings.emplace_back("linear_worse:" + config.name, !a.empty() && LinearWorse(a).holds);
  findings.emplace_back("linear_worse:" + config.pair_name, !b.empty() && LinearWorse(b).holds);
  findings.emplace_back("nonlinear_alike:" + config.name, !a.empty() && NonlinearAlike(a).holds);
  findings.emplace_back("nonlinear_alike:" + config.pair_name,
                        !b.empty() && NonlinearAlike(b).holds);
  findings.emplace_back(config.pair_name + "_better",
                        !a.empty() && !b.empty() && SecondBetter(a, b).holds);
  auto rt_below = [](const TrialOutcome& outcome) {
    for (const MethodTrial& m : outcome.methods)
      if (m.method == "rt") return m.ok && m.trans_err_mm < kCrenelMm;
    return false;
  };
  findings.emplace_back("rt_error_below_crenel:" + config.name, rt_below(first));
  findings.emplace_back("rt_error_below_crenel:" + config.pair_name, rt_below(second));
  return findings;
}

StoredTrial RunOneTrial(const SweepConfig& config, const SweepSetting& setting, int trial) {
  const std::uint64_t seed = TrialSeed(config.seed, setting.index, trial);
  const std::string source =
      config.path + ": setting " + std::to_string(setting.index) + " (factors applied)";
  TrialOutcome outcome;
  if (config.analytic) {
    SyntheticOptions options =
        ParseSweepGenerate(setting.tree, YamlContext(source, ""), "base.generate");
    options.seed = seed;
    outcome = RunAnalyticTrial(options, config.methods, config.solver);
  } else {
    sim::SimulationConfig sim = sim::ParseSimulationConfig(setting.tree, source);
    sim.seed = seed;
    sim.threads = 1;  // the sweep runs trials side by side
    outcome = RunSimulatedTrial(sim, config.extraction, config.methods, config.solver);
  }
  std::vector<std::pair<std::string, bool>> findings;
  if (config.paired()) {
    sim::SimulationConfig sim =
        sim::ParseSimulationConfig(MergeYaml(setting.tree, config.pair_overlay), source);
    sim.seed = seed;
    sim.threads = 1;
    TrialOutcome pair = RunSimulatedTrial(sim, config.extraction, config.methods, config.solver);
    findings = PairedFindings(config, outcome, pair);
    for (MethodTrial& m : outcome.methods) m.method = config.name + "/" + m.method;
    for (MethodTrial& m : pair.methods) {
      m.method = config.pair_name + "/" + m.method;
      outcome.methods.push_back(std::move(m));
    }
    // The bound and the counts are the first target's; the times are both's.
    outcome.render_s += pair.render_s;
    outcome.extract_s += pair.extract_s;
    outcome.solve_s += pair.solve_s;
    if (!pair.failure.empty() && outcome.failure.empty()) outcome.failure = pair.failure;
  }
  StoredTrial stored;
  stored.setting = setting.index;
  stored.trial = trial;
  stored.poses_used = outcome.poses_used;
  stored.points = outcome.points;
  stored.failure = outcome.failure;
  stored.rot_crlb_trace = outcome.rot_crlb_trace;
  stored.trans_crlb_trace = outcome.trans_crlb_trace;
  stored.render_s = outcome.render_s;
  stored.extract_s = outcome.extract_s;
  stored.solve_s = outcome.solve_s;
  stored.findings = findings;
  for (MethodTrial& m : outcome.methods) {
    std::vector<double>().swap(m.orthogonal_errors);  // used by the findings, not stored
    std::vector<double>().swap(m.beam_errors);
    stored.methods.push_back(std::move(m));
  }
  return stored;
}

std::string ShardText(int shard, int shards) {
  return std::to_string(shard) + "/" + std::to_string(shards);
}

}  // namespace

SweepRun RunSweep(const std::string& config_path, const std::string& out_folder,
                  const SweepOptions& options) {
  if (options.threads < 1 || options.threads > 256)
    throw InputError("--threads: expected 1..256, got " + std::to_string(options.threads));
  if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards)
    throw InputError("--shard: expected K/N with 0 <= K < N, got " +
                     ShardText(options.shard, options.shards));
  const SweepConfig config = ReadSweepConfig(config_path);
  const std::vector<SweepSetting> settings = ExpandSettings(config);
  const fs::path out = CreateResultsFolder(out_folder);
  const std::string store_path = (out / "trials.sqlite").string();
  const bool existed = fs::exists(store_path);
  SqliteDatabase db(store_path);
  CreateSweepSchema(&db);
  const std::string shard = ShardText(options.shard, options.shards);
  if (existed) {
    RequireSweepStoreFormat(&db, store_path);
    const std::string fingerprint = ReadSweepMeta(&db, "config");
    if (!options.resume && !fingerprint.empty()) {
      throw InputError(store_path +
                       ": exists: pass --resume to go on with it, or choose another --out");
    }
    if (!fingerprint.empty() && fingerprint != config.fingerprint) {
      throw InputError(store_path + ": config: made by another config than " + config_path +
                       " (its factors, trials, methods, seed or base differ)");
    }
    const std::string stored_shard = ReadSweepMeta(&db, "shard");
    if (!stored_shard.empty() && stored_shard != shard)
      throw InputError(store_path + ": shard: expected " + stored_shard + ", got " + shard);
  }
  WriteSweepMeta(&db, "config", config.fingerprint);
  WriteSweepMeta(&db, "shard", shard);
  WriteSweepMeta(&db, "format", kSweepStoreFormat);

  std::set<std::pair<int, int>> done;
  for (const StoredTrial& t : ReadTrials(&db)) done.insert({t.setting, t.trial});
  std::vector<std::pair<int, int>> todo;
  SweepRun run;
  const int total = config.Settings() * config.trials;
  for (int g = 0; g < total; ++g) {
    if (g % options.shards != options.shard) continue;
    ++run.total;
    const std::pair<int, int> key{g / config.trials, g % config.trials};
    if (done.count(key)) {
      ++run.skipped;
    } else {
      todo.push_back(key);
    }
  }

  std::mutex mutex;
  std::atomic<size_t> next{0};
  std::map<int, int> per_setting_left;
  for (const auto& key : todo) per_setting_left[key.first]++;
  const bool terminal = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  std::exception_ptr failure;
  auto worker = [&] {
    for (;;) {
      const size_t i = next++;
      if (i >= todo.size()) return;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (failure) return;
      }
      try {
        const StoredTrial trial = RunOneTrial(config, settings[todo[i].first], todo[i].second);
        std::lock_guard<std::mutex> lock(mutex);
        InsertTrial(&db, trial);
        ++run.ran;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (terminal) {
          const double rate = run.ran / std::max(elapsed, 1e-9);
          std::cerr << "\rsweep: " << run.skipped + run.ran << "/" << run.total << " trials, "
                    << Fixed(rate, 1) << " trials/s, ETA "
                    << Fixed((todo.size() - run.ran) / std::max(rate, 1e-9), 0) << " s   "
                    << std::flush;
        } else if (--per_setting_left[trial.setting] == 0) {
          std::string labels;
          for (size_t f = 0; f < config.factors.size(); ++f)
            labels +=
                (f ? ", " : "") + config.factors[f].name + " " + settings[trial.setting].labels[f];
          std::cerr << "sweep: setting " << trial.setting << " (" << labels << ") done, "
                    << run.skipped + run.ran << "/" << run.total << " trials\n";
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        return;
      }
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < options.threads; ++t) workers.emplace_back(worker);
  worker();
  for (std::thread& w : workers) w.join();
  if (terminal && !todo.empty()) std::cerr << "\n";
  if (failure) std::rethrow_exception(failure);

  std::string command = "lkcalib sweep " + config_path + " --out " + out_folder;
  if (options.shards > 1) command += " --shard " + shard;
  WriteSweepOutputs(config, settings, ReadTrials(&db), out, command);
  return run;
}

void MergeSweeps(const std::vector<std::string>& shard_folders, const std::string& out_folder) {
  if (shard_folders.empty()) throw InputError("sweep-merge: expected at least one shard folder");
  std::string fingerprint, config_path;
  std::map<std::pair<int, int>, StoredTrial> trials;
  std::set<std::string> shards_seen;
  int shards = 0;
  for (const std::string& folder : shard_folders) {
    const std::string store_path = (fs::path(folder) / "trials.sqlite").string();
    if (!fs::exists(store_path)) throw InputError(store_path + ": no results store in this shard");
    SqliteDatabase db(store_path);
    RequireSweepStoreFormat(&db, store_path);
    const std::string this_fingerprint = ReadSweepMeta(&db, "config");
    if (this_fingerprint.empty()) throw InputError(store_path + ": config: no sweep recorded");
    if (fingerprint.empty()) fingerprint = this_fingerprint;
    if (this_fingerprint != fingerprint)
      throw InputError(store_path + ": config: another sweep than " + shard_folders[0] + "'s");
    const std::string shard = ReadSweepMeta(&db, "shard");
    const size_t slash = shard.find('/');
    const int n = slash == std::string::npos ? 0 : std::stoi(shard.substr(slash + 1));
    if (shards && n != shards)
      throw InputError(std::string(store_path)
                           .append(": shard: ")
                           .append(shard)
                           .append(" is not of ")
                           .append(std::to_string(shards)));
    shards = n;
    if (!shards_seen.insert(shard).second)
      throw InputError(
          std::string(store_path).append(": shard: ").append(shard).append(" given twice"));
    for (StoredTrial& t : ReadTrials(&db)) trials[{t.setting, t.trial}] = std::move(t);
  }
  // The config the shards ran, as they recorded it: settings and labels from it.
  const YAML::Node recorded = YAML::Load(fingerprint);
  SweepConfig config;
  config.path = shard_folders[0] + "/trials.sqlite";
  config.analytic = recorded["generate"].IsDefined();
  config.base = config.analytic ? recorded["generate"] : recorded["simulate"];
  for (const YAML::Node& f : recorded["factors"]) {
    SweepFactor factor;
    factor.name = f["name"].as<std::string>();
    factor.scale = f["scale"].IsDefined();
    for (const YAML::Node& key : (factor.scale ? f["scale"] : f["key"]))
      factor.keys.push_back(key.as<std::string>());
    for (const YAML::Node& value : f["values"]) factor.values.push_back(value);
    config.factors.push_back(factor);
  }
  if (recorded["pair"]) {
    config.name = recorded["name"].as<std::string>();
    config.pair_name = recorded["pair"]["name"].as<std::string>();
    config.pair_overlay = recorded["pair"]["overlay"];
  }
  config.trials = recorded["trials"].as<int>();
  for (const YAML::Node& m : recorded["methods"]) config.methods.push_back(m.as<std::string>());
  config.seed = recorded["seed"].as<std::uint64_t>();
  config.fingerprint = fingerprint;
  const int total = config.Settings() * config.trials;
  if (static_cast<int>(trials.size()) != total) {
    throw InputError("sweep-merge: expected " + std::to_string(total) +
                     " trials over the shards, " + "got " + std::to_string(trials.size()) +
                     " (a shard is missing or unfinished)");
  }
  const std::vector<SweepSetting> settings = ExpandSettings(config);
  const fs::path out = CreateResultsFolder(out_folder);
  const std::string store_path = (out / "trials.sqlite").string();
  if (fs::exists(store_path)) throw InputError(store_path + ": exists: merge into a new folder");
  SqliteDatabase db(store_path);
  CreateSweepSchema(&db);
  WriteSweepMeta(&db, "config", fingerprint);
  WriteSweepMeta(&db, "shard", "0/1");
  WriteSweepMeta(&db, "format", kSweepStoreFormat);
  std::vector<StoredTrial> ordered;
  for (auto& [key, trial] : trials) {
    InsertTrial(&db, trial);
    ordered.push_back(trial);
  }
  std::string command = "lkcalib sweep-merge --out " + out_folder;
  for (const std::string& folder : shard_folders) command += " " + folder;
  WriteSweepOutputs(config, settings, ordered, out, command);
}

}  // namespace lkcalib
