#include "lkcalib/experiment/sweep_outputs.h"

#include <cmath>
#include <map>
#include <sstream>

#include "lkcalib/calib/registry.h"
#include "lkcalib/common/format.h"
#include "lkcalib/common/version.h"
#include "lkcalib/eval/summary.h"
#include "lkcalib/experiment/provenance.h"
#include "lkcalib/io/atomic_file.h"

namespace lkcalib {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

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

}  // namespace

void WriteSweepOutputs(const SweepConfig& config, const std::vector<SweepSetting>& settings,
                       const std::vector<StoredTrial>& trials, const std::filesystem::path& out,
                       const std::string& command) {
  const std::vector<ExtraColumn> columns = ExtraParameterColumns();
  std::ostringstream csv;
  csv << "setting" << FactorHeader(config)
      << ",trial,method,rot_err_deg,trans_err_mm,reproj_mean_cm,converged,ok,poses_used,points"
      << ExtraErrorHeader(columns) << "\n";
  for (const StoredTrial& t : trials) {
    for (const StoredMethod& m : t.methods) {
      csv << t.setting << FactorValues(settings, t.setting) << "," << t.trial << "," << m.method
          << "," << Number(m.rot_err_deg) << "," << Number(m.trans_err_mm) << ","
          << Number(m.reproj_mean_cm) << "," << (m.converged ? 1 : 0) << "," << (m.ok ? 1 : 0)
          << "," << t.poses_used << "," << t.points;
      for (const ExtraColumn& column : columns) {
        csv << ",";
        const double* error = FindExtraError(m.extra_errors, column);
        if (error) csv << Number(*error);
      }
      csv << "\n";
    }
  }
  WriteFileAtomically((out / "trials.csv").string(), csv.str());

  std::ostringstream summary, timing;
  summary << "setting" << FactorHeader(config)
          << ",method,trials,failed,rot_rmse_deg,trans_rmse_mm,rot_median_deg,trans_median_mm,"
             "rot_crlb_deg,trans_crlb_mm,rot_efficiency,trans_efficiency,reproj_mean_cm"
          << ExtraErrorHeader(columns, "_rms") << "\n";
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
      std::vector<double> rot, trans;
      std::vector<std::vector<double>> extra(columns.size());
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
        for (size_t c = 0; c < columns.size(); ++c) {
          const double* error = FindExtraError(t->methods[m].extra_errors, columns[c]);
          if (error) extra[c].push_back(*error);
        }
      }
      const double rot_rmse = Rms(rot), trans_rmse = Rms(trans);
      summary << setting.index << FactorValues(settings, setting.index) << "," << labels[m] << ","
              << of_setting.size() << "," << failed << "," << Number(rot_rmse) << ","
              << Number(trans_rmse) << "," << Number(Median(rot)) << "," << Number(Median(trans))
              << "," << Number(rot_crlb_deg) << "," << Number(trans_crlb_mm) << ","
              << Number(rot_crlb_deg > 0 ? rot_rmse / rot_crlb_deg : 0.0) << ","
              << Number(trans_crlb_mm > 0 ? trans_rmse / trans_crlb_mm : 0.0) << ","
              << Number(rot.empty() ? 0.0 : reproj / static_cast<double>(rot.size()));
      for (const std::vector<double>& errors : extra) {
        summary << "," << (errors.empty() ? "" : Number(Rms(errors)));
      }
      summary << "\n";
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

}  // namespace lkcalib
