#include "lkcalib/experiment/sweep.h"

#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "lkcalib/calib/registry.h"
#include "lkcalib/common/error.h"
#include "lkcalib/common/format.h"
#include "lkcalib/common/version.h"
#include "lkcalib/eval/findings.h"
#include "lkcalib/eval/summary.h"
#include "lkcalib/experiment/config.h"
#include "lkcalib/experiment/dataset_extraction.h"
#include "lkcalib/experiment/provenance.h"
#include "lkcalib/experiment/trial.h"
#include "lkcalib/io/atomic_file.h"
#include "lkcalib/io/yaml_fields.h"

namespace lkcalib {
namespace {

namespace fs = std::filesystem;
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// ------------------------------------------------------------------ the analytic base

// `lkcalib generate`'s options under the names of its flags.
YAML::Node GenerateDefaults() {
  const SyntheticOptions o;
  YAML::Node node(YAML::NodeType::Map);
  node["poses"] = o.num_poses;
  node["points"] = o.points_per_pose;
  node["min_distance"] = o.min_distance;
  node["max_distance"] = o.max_distance;
  node["max_tilt_deg"] = o.max_tilt_deg;
  node["max_azimuth_deg"] = o.max_azimuth_deg;
  node["target_size"] = o.target_size;
  node["range_noise"] = o.range_noise;
  node["normal_noise_deg"] = o.normal_noise_deg;
  node["distance_noise"] = o.distance_noise;
  node["rig_perturbation_deg"] = o.rig_perturbation_deg;
  node["rig_perturbation_m"] = o.rig_perturbation_m;
  return node;
}

SyntheticOptions ParseGenerate(const YAML::Node& node, const YamlContext& context,
                               const std::string& field) {
  SyntheticOptions o;
  auto number = [&](const char* key) { return context.FiniteDouble(node[key], field + "." + key); };
  auto integer = [&](const char* key) { return context.Integer(node[key], field + "." + key); };
  o.num_poses = integer("poses");
  o.points_per_pose = integer("points");
  o.min_distance = number("min_distance");
  o.max_distance = number("max_distance");
  o.max_tilt_deg = number("max_tilt_deg");
  o.max_azimuth_deg = number("max_azimuth_deg");
  o.target_size = number("target_size");
  o.range_noise = number("range_noise");
  o.normal_noise_deg = number("normal_noise_deg");
  o.distance_noise = number("distance_noise");
  o.rig_perturbation_deg = number("rig_perturbation_deg");
  o.rig_perturbation_m = number("rig_perturbation_m");
  if (o.num_poses < 3 || o.num_poses > 1000 || o.points_per_pose < 2 ||
      o.points_per_pose > 100000 || !(o.min_distance > 0) || !(o.max_distance >= o.min_distance) ||
      !(o.range_noise >= 0) || !(o.normal_noise_deg >= 0) || !(o.distance_noise >= 0) ||
      !(o.max_tilt_deg >= 0 && o.max_tilt_deg < 60) || !(o.target_size > 0)) {
    context.Fail(field,
                 "expected 3 <= poses <= 1000, 2 <= points, 0 < min_distance <= max_distance, "
                 "non-negative noise, max_tilt_deg in [0, 60), target_size > 0");
  }
  return o;
}

// ------------------------------------------------------------------ settings

YAML::Node* Walk(YAML::Node* root, const std::string& dotted, const YamlContext& context,
                 const std::string& field, std::vector<YAML::Node>* keep) {
  std::stringstream parts(dotted);
  std::string part;
  YAML::Node node = *root;
  std::vector<std::string> names;
  while (std::getline(parts, part, '.')) names.push_back(part);
  if (names.empty()) context.Fail(field, "a dotted key of the base, e.g. laser.noise_sigma_near");
  for (size_t i = 0; i + 1 < names.size(); ++i) {
    if (!node.IsMap() || !node[names[i]].IsDefined())
      context.Fail(field, "a key of the base; '" + dotted + "' is not one");
    node.reset(node[names[i]]);
  }
  if (!node.IsMap() || !node[names.back()].IsDefined() || !node[names.back()].IsScalar())
    context.Fail(field, "a number or word of the base; '" + dotted + "' is not one");
  keep->push_back(node);
  return &keep->back();
}

std::string LastPart(const std::string& dotted) {
  const size_t dot = dotted.rfind('.');
  return dot == std::string::npos ? dotted : dotted.substr(dot + 1);
}

// ------------------------------------------------------------------ SQLite

class Database {
 public:
  explicit Database(const std::string& path) : path_(path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
        SQLITE_OK) {
      const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      db_ = nullptr;
      throw InputError(path + ": cannot open the results store: " + message);
    }
    sqlite3_busy_timeout(db_, 10000);
    // Write-ahead log, synced at checkpoints: a committed trial survives the process being
    // killed (SIGKILL included); only a crash of the machine itself could cost the last
    // few. A sync per trial cost more than the trial on this machine's disk.
    sqlite3_exec(db_, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;", nullptr, nullptr,
                 nullptr);
  }
  ~Database() { sqlite3_close(db_); }
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void Exec(const std::string& sql) {
    char* error = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
      const std::string message = error ? error : "unknown error";
      sqlite3_free(error);
      throw InputError(path_ + ": " + message);
    }
  }

  class Statement {
   public:
    Statement(Database* db, const std::string& sql) : db_(db) {
      if (sqlite3_prepare_v2(db->db_, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK)
        throw InputError(db->path_ + ": " + sqlite3_errmsg(db->db_));
    }
    ~Statement() { sqlite3_finalize(statement_); }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;
    Statement& Bind(int i, double v) {
      sqlite3_bind_double(statement_, i, v);
      return *this;
    }
    Statement& Bind(int i, int v) {
      sqlite3_bind_int(statement_, i, v);
      return *this;
    }
    Statement& Bind(int i, const std::string& v) {
      sqlite3_bind_text(statement_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
      return *this;
    }
    bool Step() {
      const int code = sqlite3_step(statement_);
      if (code == SQLITE_ROW) return true;
      if (code == SQLITE_DONE) return false;
      throw InputError(db_->path_ + ": " + sqlite3_errmsg(db_->db_));
    }
    void Reset() {
      sqlite3_reset(statement_);
      sqlite3_clear_bindings(statement_);
    }
    int Int(int column) { return sqlite3_column_int(statement_, column); }
    double Double(int column) { return sqlite3_column_double(statement_, column); }
    std::string Text(int column) {
      const unsigned char* text = sqlite3_column_text(statement_, column);
      return text ? reinterpret_cast<const char*>(text) : "";
    }

   private:
    Database* db_;
    sqlite3_stmt* statement_ = nullptr;
  };

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

void CreateSchema(Database* db) {
  db->Exec(
      "CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
      "CREATE TABLE IF NOT EXISTS trials(setting INTEGER NOT NULL, trial INTEGER NOT NULL,"
      " poses_used INTEGER, points INTEGER, failure TEXT, rot_crlb_trace REAL,"
      " trans_crlb_trace REAL, render_s REAL, extract_s REAL, solve_s REAL,"
      " PRIMARY KEY(setting, trial));"
      "CREATE TABLE IF NOT EXISTS methods(setting INTEGER NOT NULL, trial INTEGER NOT NULL,"
      " ordinal INTEGER NOT NULL, method TEXT NOT NULL, ok INTEGER, failure TEXT,"
      " rot_err_deg REAL, trans_err_mm REAL, reproj_mean_cm REAL, converged INTEGER,"
      " solve_s REAL, has_unit INTEGER, scale_err REAL, offset_err_px REAL,"
      " PRIMARY KEY(setting, trial, ordinal));"
      "CREATE TABLE IF NOT EXISTS findings(setting INTEGER NOT NULL, trial INTEGER NOT NULL,"
      " ordinal INTEGER NOT NULL, finding TEXT NOT NULL, holds INTEGER,"
      " PRIMARY KEY(setting, trial, ordinal));");
}

std::string Meta(Database* db, const std::string& key) {
  Database::Statement query(db, "SELECT value FROM meta WHERE key = ?");
  query.Bind(1, key);
  return query.Step() ? query.Text(0) : "";
}

// The store's own layout: /2 added the depth unit's errors (has_unit, scale_err,
// offset_err_px) to `methods`. A store of another layout is refused, never half-read.
constexpr char kStoreFormat[] = "lkcalib-sweep-store/2";

void RequireStoreFormat(Database* db, const std::string& store_path) {
  const std::string format = Meta(db, "format");
  if (!format.empty() && format != kStoreFormat) {
    throw InputError(store_path + ": format: expected " + kStoreFormat + ", got " + format +
                     " (written by an older lkcalib): run the sweep into a new --out");
  }
}

void SetMeta(Database* db, const std::string& key, const std::string& value) {
  Database::Statement insert(db, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)");
  insert.Bind(1, key).Bind(2, value);
  insert.Step();
}

// A method's row is the trial's own record, without the per-point errors.
using StoredMethod = MethodTrial;

struct StoredTrial {
  int setting = 0, trial = 0, poses_used = 0, points = 0;
  std::string failure;
  double rot_crlb_trace = 0, trans_crlb_trace = 0, render_s = 0, extract_s = 0, solve_s = 0;
  std::vector<StoredMethod> methods;
  std::vector<std::pair<std::string, bool>> findings;  // paired mode
};

void InsertTrial(Database* db, const StoredTrial& trial) {
  db->Exec("BEGIN IMMEDIATE");
  try {
    Database::Statement insert(
        db, "INSERT OR REPLACE INTO trials VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    insert.Bind(1, trial.setting)
        .Bind(2, trial.trial)
        .Bind(3, trial.poses_used)
        .Bind(4, trial.points)
        .Bind(5, trial.failure)
        .Bind(6, trial.rot_crlb_trace)
        .Bind(7, trial.trans_crlb_trace)
        .Bind(8, trial.render_s)
        .Bind(9, trial.extract_s)
        .Bind(10, trial.solve_s);
    insert.Step();
    Database::Statement method(
        db, "INSERT OR REPLACE INTO methods VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    for (size_t m = 0; m < trial.methods.size(); ++m) {
      const StoredMethod& r = trial.methods[m];
      method.Reset();
      method.Bind(1, trial.setting)
          .Bind(2, trial.trial)
          .Bind(3, static_cast<int>(m))
          .Bind(4, r.method)
          .Bind(5, r.ok ? 1 : 0)
          .Bind(6, r.failure)
          .Bind(7, r.rot_err_deg)
          .Bind(8, r.trans_err_mm)
          .Bind(9, r.reproj_mean_cm)
          .Bind(10, r.converged ? 1 : 0)
          .Bind(11, r.solve_s)
          .Bind(12, r.has_unit ? 1 : 0)
          .Bind(13, r.scale_err)
          .Bind(14, r.offset_err_px);
      method.Step();
    }
    Database::Statement finding(db, "INSERT OR REPLACE INTO findings VALUES(?, ?, ?, ?, ?)");
    for (size_t f = 0; f < trial.findings.size(); ++f) {
      finding.Reset();
      finding.Bind(1, trial.setting)
          .Bind(2, trial.trial)
          .Bind(3, static_cast<int>(f))
          .Bind(4, trial.findings[f].first)
          .Bind(5, trial.findings[f].second ? 1 : 0);
      finding.Step();
    }
    db->Exec("COMMIT");
  } catch (...) {
    db->Exec("ROLLBACK");
    throw;
  }
}

std::vector<StoredTrial> ReadTrials(Database* db) {
  std::vector<StoredTrial> trials;
  std::map<std::pair<int, int>, size_t> index;
  Database::Statement query(db, "SELECT * FROM trials ORDER BY setting, trial");
  while (query.Step()) {
    StoredTrial t;
    t.setting = query.Int(0);
    t.trial = query.Int(1);
    t.poses_used = query.Int(2);
    t.points = query.Int(3);
    t.failure = query.Text(4);
    t.rot_crlb_trace = query.Double(5);
    t.trans_crlb_trace = query.Double(6);
    t.render_s = query.Double(7);
    t.extract_s = query.Double(8);
    t.solve_s = query.Double(9);
    index[{t.setting, t.trial}] = trials.size();
    trials.push_back(t);
  }
  Database::Statement methods(db, "SELECT * FROM methods ORDER BY setting, trial, ordinal");
  while (methods.Step()) {
    const auto at = index.find({methods.Int(0), methods.Int(1)});
    if (at == index.end()) continue;  // a method row without its trial: not committed whole
    StoredMethod m;
    m.method = methods.Text(3);
    m.ok = methods.Int(4) != 0;
    m.failure = methods.Text(5);
    m.rot_err_deg = methods.Double(6);
    m.trans_err_mm = methods.Double(7);
    m.reproj_mean_cm = methods.Double(8);
    m.converged = methods.Int(9) != 0;
    m.solve_s = methods.Double(10);
    m.has_unit = methods.Int(11) != 0;
    m.scale_err = methods.Double(12);
    m.offset_err_px = methods.Double(13);
    trials[at->second].methods.push_back(m);
  }
  Database::Statement findings(db, "SELECT * FROM findings ORDER BY setting, trial, ordinal");
  while (findings.Step()) {
    const auto at = index.find({findings.Int(0), findings.Int(1)});
    if (at == index.end()) continue;
    trials[at->second].findings.emplace_back(findings.Text(3), findings.Int(4) != 0);
  }
  return trials;
}

// ------------------------------------------------------------------ outputs

std::string Number(double value) { return Fixed(value, 6); }

std::string FactorHeader(const SweepConfig& config) {
  std::string header;
  for (const SweepFactor& factor : config.factors) header += "," + factor.name;
  return header;
}

std::string FactorValues(const std::vector<SweepSetting>& settings, int setting) {
  std::string values;
  for (const std::string& label : settings[setting].labels) values += "," + CsvField(label);
  return values;
}

double Rms(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v * v;
  return values.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(values.size()));
}

void WriteOutputs(const SweepConfig& config, const std::vector<SweepSetting>& settings,
                  const std::vector<StoredTrial>& trials, const fs::path& out,
                  const std::string& command) {
  std::ostringstream csv;
  csv << "setting" << FactorHeader(config)
      << ",trial,method,rot_err_deg,trans_err_mm,reproj_mean_cm,converged,ok,poses_used,points,"
         "scale_err,offset_err_px\n";
  for (const StoredTrial& t : trials) {
    for (const StoredMethod& m : t.methods) {
      csv << t.setting << FactorValues(settings, t.setting) << "," << t.trial << "," << m.method
          << "," << Number(m.rot_err_deg) << "," << Number(m.trans_err_mm) << ","
          << Number(m.reproj_mean_cm) << "," << (m.converged ? 1 : 0) << "," << (m.ok ? 1 : 0)
          << "," << t.poses_used << "," << t.points << ","
          << (m.has_unit ? Number(m.scale_err) + "," + Number(m.offset_err_px) : std::string(","))
          << "\n";
    }
  }
  WriteFileAtomically((out / "trials.csv").string(), csv.str());

  std::ostringstream summary, timing;
  summary << "setting" << FactorHeader(config)
          << ",method,trials,failed,rot_rmse_deg,trans_rmse_mm,rot_median_deg,trans_median_mm,"
             "rot_crlb_deg,trans_crlb_mm,rot_efficiency,trans_efficiency,reproj_mean_cm,"
             "scale_err_rms,offset_err_rms_px\n";
  timing << "setting" << FactorHeader(config)
         << ",trials,render_s,extract_s,solve_s,trial_s   # means, wall time; not reproducible\n";
  for (const SweepSetting& setting : settings) {
    std::vector<const StoredTrial*> of_setting;
    for (const StoredTrial& t : trials)
      if (t.setting == setting.index) of_setting.push_back(&t);
    if (of_setting.empty()) continue;
    // The bound of a random design: the mean of each trial's bound.
    double rot_bound = 0, trans_bound = 0, render = 0, extract = 0, solve = 0;
    int bounded = 0;
    for (const StoredTrial* t : of_setting) {
      if (t->rot_crlb_trace > 0 && t->trans_crlb_trace > 0) {
        rot_bound += t->rot_crlb_trace;
        trans_bound += t->trans_crlb_trace;
        ++bounded;
      }
      render += t->render_s;
      extract += t->extract_s;
      solve += t->solve_s;
    }
    const double n = static_cast<double>(of_setting.size());
    timing << setting.index << FactorValues(settings, setting.index) << "," << of_setting.size()
           << "," << Fixed(render / n, 4) << "," << Fixed(extract / n, 4) << ","
           << Fixed(solve / n, 4) << "," << Fixed((render + extract + solve) / n, 4) << "\n";
    const double rot_crlb_deg = bounded ? std::sqrt(rot_bound / bounded) * kRadToDeg : 0.0;
    const double trans_crlb_mm = bounded ? std::sqrt(trans_bound / bounded) * 1e3 : 0.0;
    const std::vector<std::string> labels = config.Labels();
    for (size_t m = 0; m < labels.size(); ++m) {
      std::vector<double> rot, trans, scale, offset;
      double reproj = 0;
      int failed = 0;
      for (const StoredTrial* t : of_setting) {
        if (m >= t->methods.size() || !t->methods[m].ok) {
          ++failed;
          continue;
        }
        rot.push_back(t->methods[m].rot_err_deg);
        trans.push_back(t->methods[m].trans_err_mm);
        reproj += t->methods[m].reproj_mean_cm;
        if (t->methods[m].has_unit) {
          scale.push_back(t->methods[m].scale_err);
          offset.push_back(t->methods[m].offset_err_px);
        }
      }
      const double rot_rmse = Rms(rot), trans_rmse = Rms(trans);
      summary << setting.index << FactorValues(settings, setting.index) << "," << labels[m] << ","
              << of_setting.size() << "," << failed << "," << Number(rot_rmse) << ","
              << Number(trans_rmse) << "," << Number(Median(rot)) << "," << Number(Median(trans))
              << "," << Number(rot_crlb_deg) << "," << Number(trans_crlb_mm) << ","
              << Number(rot_crlb_deg > 0 ? rot_rmse / rot_crlb_deg : 0.0) << ","
              << Number(trans_crlb_mm > 0 ? trans_rmse / trans_crlb_mm : 0.0) << ","
              << Number(rot.empty() ? 0.0 : reproj / static_cast<double>(rot.size())) << ","
              << (scale.empty() ? "" : Number(Rms(scale))) << ","
              << (offset.empty() ? "" : Number(Rms(offset))) << "\n";
    }
  }
  WriteFileAtomically((out / "summary.csv").string(), summary.str());
  if (config.paired()) {
    // The share of the trials in which each finding holds, per setting (the findings map).
    std::ostringstream findings;
    findings << "setting" << FactorHeader(config) << ",finding,trials,holds_fraction\n";
    for (const SweepSetting& setting : settings) {
      std::vector<std::string> names;
      std::map<std::string, std::pair<int, int>> counts;  // holds, trials
      for (const StoredTrial& t : trials) {
        if (t.setting != setting.index) continue;
        for (const auto& [finding, holds] : t.findings) {
          if (!counts.count(finding)) names.push_back(finding);
          counts[finding].first += holds ? 1 : 0;
          counts[finding].second += 1;
        }
      }
      for (const std::string& finding : names) {
        const auto& [holds, count] = counts[finding];
        findings << setting.index << FactorValues(settings, setting.index) << "," << finding << ","
                 << count << "," << Fixed(static_cast<double>(holds) / count, 4) << "\n";
      }
    }
    WriteFileAtomically((out / "findings.csv").string(), findings.str());
  }
  WriteFileAtomically((out / "timing.csv").string(), timing.str());

  YAML::Node run(YAML::NodeType::Map);
  run["command"] = command;
  run["lkcalib"] = VersionLine();
  run["libraries"] = LibraryVersions();
  run["config"] = YAML::Load(config.fingerprint);
  YAML::Emitter emitter;
  emitter << run;
  WriteFileAtomically((out / "run.yaml").string(),
                      std::string("# How this folder was made; timing.csv and this file change "
                                  "from run to run.\n") +
                          emitter.c_str() + "\n");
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
        ParseGenerate(setting.tree, YamlContext(source, ""), "base.generate");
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

std::vector<std::string> SweepConfig::Labels() const {
  if (!paired()) return methods;
  std::vector<std::string> labels;
  for (const std::string& target : {name, pair_name})
    for (const std::string& method : methods) labels.push_back(target + "/" + method);
  return labels;
}

int SweepConfig::Settings() const {
  int count = 1;
  for (const SweepFactor& factor : factors) count *= static_cast<int>(factor.values.size());
  return count;
}

std::uint64_t TrialSeed(std::uint64_t config_seed, int setting, int trial) {
  // splitmix64 over the three numbers: independent streams, no dependence on the order in
  // which trials run.
  auto mix = [](std::uint64_t z) {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  const std::uint64_t value = mix(mix(mix(config_seed) ^ static_cast<std::uint64_t>(setting)) ^
                                  static_cast<std::uint64_t>(trial));
  return value >> 33;  // fits the configs' non-negative 31-bit seeds
}

SweepConfig ReadSweepConfig(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  const YamlContext context(path, "");
  RequireKnownKeys(root, context, "",
                   {"format", "description", "base", "extraction", "factors", "trials", "methods",
                    "seed", "loss"});
  const std::string format = context.String(context.Require(root, "", "format"), "format");
  if (format != kSweepFormat)
    context.Fail("format", std::string("expected '") + kSweepFormat + "', got '" + format + "'");
  SweepConfig config;
  config.path = path;

  const YAML::Node base = context.Require(root, "", "base");
  RequireKnownKeys(base, context, "base", {"simulate", "overlay", "generate", "name", "pair"});
  if (base["generate"]) {
    if (base["simulate"] || base["overlay"])
      context.Fail("base", "either generate or simulate (with an overlay), not both");
    config.analytic = true;
    const YAML::Node generate = base["generate"];
    YAML::Node tree = GenerateDefaults();
    if (!generate.IsNull()) {
      RequireKnownKeys(generate, context, "base.generate",
                       {"poses", "points", "min_distance", "max_distance", "max_tilt_deg",
                        "max_azimuth_deg", "target_size", "range_noise", "normal_noise_deg",
                        "distance_noise", "rig_perturbation_deg", "rig_perturbation_m"});
      tree = MergeYaml(tree, generate);
    }
    ParseGenerate(tree, context, "base.generate");
    config.base = tree;
  } else if (base["simulate"]) {
    const std::string sim_path =
        ResolveConfigPath(path, context.String(base["simulate"], "base.simulate"));
    YAML::Node overlay;
    if (base["overlay"]) overlay = ReadOverlay(base["overlay"], context, path, "base.overlay");
    // Every key with its default: factors can name any of them.
    config.base =
        sim::ParseSimulationConfig(MergeYaml(LoadYamlWithBase(sim_path), overlay), sim_path)
            .resolved;
    if (base["pair"]) {
      const YAML::Node pair = base["pair"];
      RequireKnownKeys(pair, context, "base.pair", {"name", "overlay"});
      config.name = base["name"] ? context.String(base["name"], "base.name") : "first";
      config.pair_name =
          context.String(context.Require(pair, "base.pair", "name"), "base.pair.name");
      if (config.pair_name == config.name)
        context.Fail("base.pair.name", "expected a name other than base.name");
      config.pair_overlay = ReadOverlay(context.Require(pair, "base.pair", "overlay"), context,
                                        path, "base.pair.overlay");
    } else if (base["name"]) {
      context.Fail("base.name", "only with base.pair (the paired, findings mode)");
    }
  } else {
    context.Fail("base", "expected 'simulate' (a sim config) or 'generate' (analytic)");
  }

  config.extraction = ParseExtractionOptions(root["extraction"], context, "extraction");
  if (root["loss"]) {
    std::string error;
    const std::optional<RobustLoss> loss =
        RobustLoss::Parse(context.String(root["loss"], "loss"), &error);
    if (!loss) context.Fail("loss", error);
    config.solver.loss = *loss;
  }
  config.solver.rt.compute_covariance = false;  // not used by the sweep

  const YAML::Node factors = context.Require(root, "", "factors");
  if (!factors.IsSequence() || factors.size() == 0)
    context.Fail("factors", "a list of {key or scale, values}", factors);
  std::set<std::string> names;
  for (size_t i = 0; i < factors.size(); ++i) {
    const std::string field = "factors[" + std::to_string(i) + "]";
    RequireKnownKeys(factors[i], context, field, {"name", "key", "scale", "values"});
    SweepFactor factor;
    if (factors[i]["key"] && factors[i]["scale"])
      context.Fail(field, "either key (set) or scale (multiply), not both");
    if (factors[i]["key"]) {
      factor.keys.push_back(context.String(factors[i]["key"], field + ".key"));
    } else if (factors[i]["scale"]) {
      factor.scale = true;
      const YAML::Node keys = factors[i]["scale"];
      if (keys.IsScalar()) {
        factor.keys.push_back(keys.Scalar());
      } else if (keys.IsSequence() && keys.size() > 0) {
        for (size_t k = 0; k < keys.size(); ++k)
          factor.keys.push_back(context.String(keys[k], field + ".scale"));
      } else {
        context.Fail(field + ".scale", "a dotted key or a list of them", keys);
      }
    } else {
      context.Fail(field, "expected 'key' (a dotted key set to each value) or 'scale'");
    }
    factor.name = factors[i]["name"] ? context.String(factors[i]["name"], field + ".name")
                                     : (factor.scale ? "scale_" + LastPart(factor.keys[0])
                                                     : LastPart(factor.keys[0]));
    if (!names.insert(factor.name).second)
      context.Fail(field + ".name", "expected unique factor names, '" + factor.name + "' repeats");
    const YAML::Node values = context.Require(factors[i], field, "values");
    if (!values.IsSequence() || values.size() == 0)
      context.Fail(field + ".values", "a non-empty list", values);
    for (size_t k = 0; k < values.size(); ++k) {
      if (!values[k].IsScalar()) context.Fail(field + ".values", "numbers or words", values[k]);
      if (factor.scale) context.FiniteDouble(values[k], field + ".values");
      factor.values.push_back(values[k]);
    }
    config.factors.push_back(factor);
  }
  if (config.Settings() > 100000) context.Fail("factors", "expected at most 100000 settings");
  config.trials = context.Integer(context.Require(root, "", "trials"), "trials");
  if (config.trials < 1 || config.trials > 1000000) context.Fail("trials", "expected 1..1000000");
  const int seed = context.Integer(context.Require(root, "", "seed"), "seed");
  if (seed < 0) context.Fail("seed", "expected a non-negative integer");
  config.seed = static_cast<std::uint64_t>(seed);
  config.methods = ParseMethods(root["methods"], context, path);
  if (config.analytic) {
    // Analytic correspondences have no depth camera: "all" leaves out what needs one.
    const YAML::Node methods = root["methods"];
    const bool all = !methods.IsDefined() || methods.IsNull() ||
                     (methods.IsScalar() && methods.Scalar() == "all");
    const DepthCameraFilter filter = KeepMethodsWithoutDepthCamera(all, &config.methods);
    if (!filter.refused.empty()) {
      context.Fail("methods", filter.refused +
                                  " needs a depth camera's intrinsics: expected a simulated base "
                                  "(base.simulate), not base.generate");
    }
  }

  // Every setting must parse: a bad value is found now, not in a trial half-way.
  const std::vector<SweepSetting> settings = ExpandSettings(config);
  for (const SweepSetting& setting : settings) {
    const std::string source = path + ": setting " + std::to_string(setting.index);
    if (config.analytic) {
      ParseGenerate(setting.tree, YamlContext(source, ""), "base.generate");
    } else {
      sim::ParseSimulationConfig(setting.tree, source);
      if (config.paired())
        sim::ParseSimulationConfig(MergeYaml(setting.tree, config.pair_overlay),
                                   source + " (pair)");
    }
  }

  YAML::Node fingerprint(YAML::NodeType::Map);
  fingerprint["format"] = kSweepFormat;
  fingerprint[config.analytic ? "generate" : "simulate"] = config.base;
  if (!config.analytic) fingerprint["extraction"] = FormatExtractionOptions(config.extraction);
  fingerprint["loss"] = config.solver.loss.ToString();
  if (config.paired()) {
    fingerprint["name"] = config.name;
    fingerprint["pair"]["name"] = config.pair_name;
    fingerprint["pair"]["overlay"] = config.pair_overlay;
  }
  for (const SweepFactor& factor : config.factors) {
    YAML::Node f(YAML::NodeType::Map);
    f["name"] = factor.name;
    for (const std::string& key : factor.keys) f[factor.scale ? "scale" : "key"].push_back(key);
    for (const YAML::Node& value : factor.values) f["values"].push_back(value.Scalar());
    fingerprint["factors"].push_back(f);
  }
  fingerprint["trials"] = config.trials;
  for (const std::string& method : config.methods) fingerprint["methods"].push_back(method);
  fingerprint["seed"] = config.seed;
  YAML::Emitter emitter;
  emitter << fingerprint;
  config.fingerprint = emitter.c_str();
  return config;
}

std::vector<SweepSetting> ExpandSettings(const SweepConfig& config) {
  const YamlContext context(config.path, "");
  std::vector<SweepSetting> settings;
  const int count = config.Settings();
  for (int index = 0; index < count; ++index) {
    SweepSetting setting;
    setting.index = index;
    setting.tree = YAML::Clone(config.base);
    int rest = index;
    std::vector<int> choice(config.factors.size());
    for (size_t f = config.factors.size(); f-- > 0;) {
      const int n = static_cast<int>(config.factors[f].values.size());
      choice[f] = rest % n;
      rest /= n;
    }
    for (size_t f = 0; f < config.factors.size(); ++f) {
      const SweepFactor& factor = config.factors[f];
      const YAML::Node& value = factor.values[choice[f]];
      setting.labels.push_back(value.Scalar());
      for (const std::string& key : factor.keys) {
        std::vector<YAML::Node> keep;
        const std::string field = "factors[" + std::to_string(f) + "]";
        YAML::Node* parent = Walk(&setting.tree, key, context, field, &keep);
        const std::string leaf = LastPart(key);
        if (factor.scale) {
          std::string where = field;
          where.append(": ").append(key);
          const double base_value = context.FiniteDouble((*parent)[leaf], where);
          (*parent)[leaf] = base_value * value.as<double>();
        } else {
          (*parent)[leaf] = YAML::Clone(value);
        }
      }
    }
    settings.push_back(setting);
  }
  return settings;
}

SweepRun RunSweep(const std::string& config_path, const std::string& out_folder,
                  const SweepOptions& options) {
  if (options.threads < 1 || options.threads > 256)
    throw InputError("--threads: expected 1..256, got " + std::to_string(options.threads));
  if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards)
    throw InputError("--shard: expected K/N with 0 <= K < N, got " +
                     ShardText(options.shard, options.shards));
  const SweepConfig config = ReadSweepConfig(config_path);
  const std::vector<SweepSetting> settings = ExpandSettings(config);
  const fs::path out(out_folder);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError(out_folder + ": cannot create the results folder: " + ec.message());
  const std::string store_path = (out / "trials.sqlite").string();
  const bool existed = fs::exists(store_path);
  Database db(store_path);
  CreateSchema(&db);
  const std::string shard = ShardText(options.shard, options.shards);
  if (existed) {
    RequireStoreFormat(&db, store_path);
    const std::string fingerprint = Meta(&db, "config");
    if (!options.resume && !fingerprint.empty()) {
      throw InputError(store_path +
                       ": exists: pass --resume to go on with it, or choose another --out");
    }
    if (!fingerprint.empty() && fingerprint != config.fingerprint) {
      throw InputError(store_path + ": config: made by another config than " + config_path +
                       " (its factors, trials, methods, seed or base differ)");
    }
    const std::string stored_shard = Meta(&db, "shard");
    if (!stored_shard.empty() && stored_shard != shard)
      throw InputError(store_path + ": shard: expected " + stored_shard + ", got " + shard);
  }
  SetMeta(&db, "config", config.fingerprint);
  SetMeta(&db, "shard", shard);
  SetMeta(&db, "format", kStoreFormat);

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
  WriteOutputs(config, settings, ReadTrials(&db), out, command);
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
    Database db(store_path);
    RequireStoreFormat(&db, store_path);
    const std::string this_fingerprint = Meta(&db, "config");
    if (this_fingerprint.empty()) throw InputError(store_path + ": config: no sweep recorded");
    if (fingerprint.empty()) fingerprint = this_fingerprint;
    if (this_fingerprint != fingerprint)
      throw InputError(store_path + ": config: another sweep than " + shard_folders[0] + "'s");
    const std::string shard = Meta(&db, "shard");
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
  const fs::path out(out_folder);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw InputError(out_folder + ": cannot create the results folder: " + ec.message());
  const std::string store_path = (out / "trials.sqlite").string();
  if (fs::exists(store_path)) throw InputError(store_path + ": exists: merge into a new folder");
  Database db(store_path);
  CreateSchema(&db);
  SetMeta(&db, "config", fingerprint);
  SetMeta(&db, "shard", "0/1");
  SetMeta(&db, "format", kStoreFormat);
  std::vector<StoredTrial> ordered;
  for (auto& [key, trial] : trials) {
    InsertTrial(&db, trial);
    ordered.push_back(trial);
  }
  std::string command = "lkcalib sweep-merge --out " + out_folder;
  for (const std::string& folder : shard_folders) command += " " + folder;
  WriteOutputs(config, settings, ordered, out, command);
}

}  // namespace lkcalib
