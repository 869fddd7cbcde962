#include "lkcalib/experiment/report.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "lkcalib/calib/registry.h"
#include "lkcalib/common/format.h"
#include "lkcalib/eval/findings.h"
#include "lkcalib/eval/kruskal_wallis.h"
#include "lkcalib/eval/summary.h"
#include "lkcalib/eval/tables.h"
#include "lkcalib/geometry/transform_error.h"

namespace lkcalib {
namespace {

// A calibration error "hidden" by its residual: a translation error more than this many
// times the mean orthogonal reprojection error, or a rotation error above this.
constexpr double kHiddenErrorFactor = 3.0;
constexpr double kHiddenRotationDeg = 2.0;

// "one" to "nine", then digits.
std::string CountWord(size_t n) {
  static const char* const kWords[] = {"zero", "one", "two",   "three", "four",
                                       "five", "six", "seven", "eight", "nine"};
  return n < 10 ? kWords[n] : std::to_string(n);
}

bool HidesError(const TransformError& error, double mean_residual) {
  return error.translation_m > kHiddenErrorFactor * mean_residual ||
         error.rotation_deg() > kHiddenRotationDeg;
}

std::vector<Table1Column> Table1Columns(const TargetRun& run, const ExperimentConfig& config,
                                        bool lopo) {
  std::vector<Table1Column> columns;
  for (const std::string& method : config.methods) {
    const ErrorSample& sample = (lopo ? run.lopo : run.in_sample).at(method);
    columns.push_back(
        {method, SummarizeAbsolute(sample.orthogonal), SummarizeAbsolute(sample.beam)});
  }
  return columns;
}

std::vector<std::string> PaperHeadings(const ExperimentConfig& config) {
  std::vector<std::string> headings;
  for (const std::string& method : config.methods)
    headings.emplace_back(FindSolver(method)->paper_name);
  return headings;
}

// The methods the paper had (those of its Table 1 in `reference`, or all but the ones
// beyond it when there is no reference): what the paper's findings are checked on.
std::vector<std::string> PaperMethods(const ExperimentConfig& config,
                                      const PaperReference& reference,
                                      const std::vector<TargetRun>& runs) {
  std::vector<std::string> in_reference, not_beyond;
  for (const std::string& m : config.methods) {
    bool in_paper = false;
    for (const TargetRun& run : runs)
      in_paper = in_paper || reference.Table1(run.name, "mean", "orthogonal", m).has_value();
    if (in_paper) in_reference.push_back(m);
    const SolverSpec* spec = FindSolver(m);
    if (spec != nullptr && !spec->needs_depth_camera) not_beyond.push_back(m);
  }
  return in_reference.empty() ? not_beyond : in_reference;
}

const TargetRun* FindRun(const std::vector<TargetRun>& runs, const std::string& name) {
  for (const TargetRun& run : runs) {
    if (run.name == name) return &run;
  }
  return nullptr;
}

// The in-sample error samples of the methods, as the findings (eval/findings.h) take them.
std::vector<MethodErrors> InSampleErrors(const TargetRun& run,
                                         const std::vector<std::string>& methods) {
  std::vector<MethodErrors> errors;
  for (const std::string& m : methods) {
    const ErrorSample& sample = run.in_sample.at(m);
    errors.push_back({m, sample.orthogonal, sample.beam});
  }
  return errors;
}

}  // namespace

ExperimentTables BuildTables(const std::vector<TargetRun>& runs, const ExperimentConfig& config,
                             bool lopo) {
  std::ostringstream errors, t1, md, tex, t2, t3;
  errors << "target,method,metric,pose,point,error_m\n";
  t1 << "target,stat,metric,method,value_cm\n";
  t2 << "target,metric,method_a,method_b,H,p\n";
  t3 << "method,metric,H,p\n";
  const std::vector<std::string> headings = PaperHeadings(config);
  for (const TargetRun& run : runs) {
    const auto& samples = lopo ? run.lopo : run.in_sample;
    for (const std::string& method : config.methods) {
      const ErrorSample& s = samples.at(method);
      for (const char* metric : kTable1Metrics) {
        const std::vector<double>& values = s.Values(metric);
        for (size_t i = 0; i < values.size(); ++i) {
          errors << run.name << "," << method << "," << metric << "," << s.pose[i] << ","
                 << s.point[i] << "," << RoundTrip(values[i]) << "\n";
        }
      }
    }
    const std::vector<Table1Column> columns = Table1Columns(run, config, lopo);
    const Table1Cell cell = [&columns](int stat, int metric, size_t c) {
      return Fixed(100 * columns[c].Value(stat, metric), 2);
    };
    t1 << FormatTable1Csv(run.name, columns);
    md << "### " << run.name << (lopo ? " (leave-one-pose-out)" : " (in sample, as the paper)")
       << "\n\n"
       << FormatTable1Markdown(headings, cell, "---:") << "\n";
    tex << "% " << run.name << "\n" << FormatTable1Latex(headings, cell) << "\n";
    for (const char* metric : kTable1Metrics) {
      for (size_t a = 0; a < config.methods.size(); ++a) {
        for (size_t b = a + 1; b < config.methods.size(); ++b) {
          const KruskalWallisResult kw =
              KruskalWallis({samples.at(config.methods[a]).Values(metric),
                             samples.at(config.methods[b]).Values(metric)});
          t2 << run.name << "," << metric << "," << config.methods[a] << "," << config.methods[b]
             << "," << RoundTrip(kw.h) << "," << RoundTrip(kw.p) << "\n";
        }
      }
    }
  }
  if (config.table3_targets.size() == 2) {
    const TargetRun* first = FindRun(runs, config.table3_targets[0]);
    const TargetRun* second = FindRun(runs, config.table3_targets[1]);
    for (const std::string& method : config.methods) {
      for (const char* metric : kTable1Metrics) {
        const auto& a = lopo ? first->lopo : first->in_sample;
        const auto& b = lopo ? second->lopo : second->in_sample;
        const KruskalWallisResult kw =
            KruskalWallis({a.at(method).Values(metric), b.at(method).Values(metric)});
        t3 << method << "," << metric << "," << RoundTrip(kw.h) << "," << RoundTrip(kw.p) << "\n";
      }
    }
  }
  return {errors.str(), t1.str(), md.str(), tex.str(), t2.str(), t3.str()};
}

std::string BuildGroundTruthErrors(const std::vector<TargetRun>& runs) {
  std::ostringstream out;
  bool any = false;
  const std::vector<ExtraColumn> columns = ExtraParameterColumns();
  out << "target,method,rot_err_deg,trans_err_mm" << ExtraErrorHeader(columns) << "\n";
  for (const TargetRun& run : runs) {
    if (!run.ground_truth) continue;
    any = true;
    for (const SolverResult& result : run.results) {
      const TransformError error = ErrorBetween(result.depth_from_laser, *run.ground_truth);
      out << run.name << "," << result.method << "," << RoundTrip(error.rotation_deg()) << ","
          << RoundTrip(error.translation_mm());
      const ExtraTruth errors =
          result.extras ? ExtraErrors(*result.extras, run.true_extras) : ExtraTruth();
      for (const ExtraColumn& column : columns) {
        out << ",";
        if (!result.extras || result.extras->spec != column.spec) continue;
        if (const double* value = FindExtraError(errors, column)) out << RoundTrip(*value);
      }
      out << "\n";
    }
  }
  return any ? out.str() : std::string();
}

std::string BuildReadme(const std::vector<TargetRun>& runs, const ExperimentConfig& config,
                        const PaperReference& reference, const std::string& command) {
  std::ostringstream out;
  out << "# Reproduction of Devaux, Hadj-Abdelkader & Colle (RFIA 2014), Tables 1-3 and Figure "
         "6\n\n";
  out << "Everything in this folder was written by\n\n```\n" << command << "\n```\n\n";
  out << "(`scripts/reproduce` runs it, then `scripts/plot_figures.py` for the PNG figures). The "
         "data are "
         "simulated captures (`experiments/sim/`), so the ground truth is known: the paper's were "
         "real. "
         "The statistics below are **in sample**, as the paper's: every pose is used to calibrate "
         "and to "
         "measure. `*_lopo.*` files hold the same tables **leave-one-pose-out** (calibrate without "
         "a pose, "
         "measure on it), the honest estimate of the error on new data.\n\n";
  out << "## Table 1: reprojection error (cm), ours beside the paper's\n\n";
  out << "Each cell: ours / paper (ratio ours ÷ paper). `rt-ipopt` is compared with the paper's R "
         "& t opt.\n\n";
  for (const TargetRun& run : runs) {
    const std::vector<Table1Column> columns = Table1Columns(run, config, /*lopo=*/false);
    const Table1Cell cell = [&](int stat, int metric, size_t c) {
      const double ours = 100 * columns[c].Value(stat, metric);
      std::string text = Fixed(ours, 2);
      const std::optional<double> paper =
          reference.Table1(run.name, kTable1Stats[stat], kTable1Metrics[metric], columns[c].method);
      if (paper) {
        text += " / " + Fixed(*paper, 2);
        if (*paper > 0) text += " (" + Fixed(ours / *paper, 2) + ")";
      }
      return text;
    };
    out << "### " << run.name << "\n\n" << FormatTable1Markdown(PaperHeadings(config), cell, "---");
    out << "\n";
    if (run.ground_truth) {
      out << "Error of each calibration against the simulator's ground truth (" << run.name
          << "): ";
      for (size_t i = 0; i < run.results.size(); ++i) {
        const TransformError error =
            ErrorBetween(run.results[i].depth_from_laser, *run.ground_truth);
        out << (i ? "; " : "") << run.results[i].method << " " << Fixed(error.rotation_deg(), 2)
            << "° / " << Fixed(error.translation_mm(), 1) << " mm";
      }
      out << " (`ground_truth_errors.csv`).\n\n";
    }
  }
  // What the reprojection error cannot show: the error of the calibration itself, and
  // whether it is larger than the residual suggests (computed, target by target).
  bool any_truth = false;
  for (const TargetRun& run : runs) any_truth = any_truth || run.ground_truth.has_value();
  if (any_truth) {
    out << "## What the ground truth adds\n\n";
    std::vector<std::string> hidden;  // targets whose rt error the residual hides
    for (const TargetRun& run : runs) {
      if (!run.ground_truth) continue;
      for (const SolverResult& result : run.results) {
        if (result.method != "rt") continue;
        const TransformError error = ErrorBetween(result.depth_from_laser, *run.ground_truth);
        const double residual = MeanError(run, "rt", "orthogonal", false);
        const bool hides = HidesError(error, residual);
        if (hides) hidden.push_back(run.name);
        out << "- " << run.name << ": `rt` reprojects with a mean orthogonal error of "
            << Fixed(100 * residual, 2) << " cm, " << (hides ? "yet" : "and") << " it is "
            << Fixed(error.rotation_deg(), 2) << "° and " << Fixed(error.translation_mm(), 1)
            << " mm from the true depth_from_laser"
            << (hides
                    ? " (more than " + Fixed(kHiddenErrorFactor, 0) +
                          " times its mean residual, or over " + Fixed(kHiddenRotationDeg, 0) + "°)"
                    : ", in line with its residual")
            << ".\n";
      }
    }
    if (!hidden.empty()) {
      out << "\nA small in-sample reprojection error does not mean an accurate extrinsic";
      std::string names;
      for (const std::string& name : hidden) names += (names.empty() ? "" : ", ") + name;
      out << " (" << names
          << "): the weakly observed directions (the laser's tilt and height) "
             "absorb what the rigid model cannot represent";
      std::string unit_error;
      for (const TargetRun& run : runs) {
        if (!run.unit_error.empty()) unit_error = run.unit_error;
      }
      if (!unit_error.empty()) {
        out << ", here the simulated Kinect's own calibration error (" << unit_error << ")";
      } else {
        out << ", here the depth quantisation, noise and crenels";
      }
      out << ", and the residual stays small.\n";
    }
    // rt-depth models the unit's own error: how close it came, to the extrinsic and to the unit.
    for (const TargetRun& run : runs) {
      if (!run.ground_truth) continue;
      for (const SolverResult& result : run.results) {
        if (!result.extras) continue;
        const TransformError error = ErrorBetween(result.depth_from_laser, *run.ground_truth);
        const ExtraParameters& extras = *result.extras;
        const ExtraParametersSpec& spec = *extras.spec;
        out << "\n- " << run.name << ": `" << result.method << "`, which estimates " << spec.what
            << " with the extrinsic, is " << Fixed(error.rotation_deg(), 2) << "° and "
            << Fixed(error.translation_mm(), 1) << " mm from the truth; it found ";
        std::string truth;
        size_t truths = 0;
        for (size_t i = 0; i < extras.estimates.size(); ++i) {
          const ExtraParameterSpec& p = spec.parameters[i];
          const std::string unit = *p.unit ? std::string(" ") + p.unit : "";
          const bool vowel = std::string("aeiou").find(p.label[0]) != std::string::npos;
          out << (i ? " and " : "") << (vowel ? "an " : "a ") << p.label << " of "
              << Fixed(extras.estimates[i].value, p.decimals) << " ± "
              << Fixed(extras.estimates[i].std_dev, p.decimals) << unit;
          for (const auto& [name, value] : run.true_extras) {
            if (name != p.name) continue;
            truth += (truths++ ? " and " : "") + Fixed(value, p.decimals) + unit;
          }
        }
        if (truths == extras.estimates.size()) out << " (truth " << truth << ")";
        out << "; largest correlations with the extrinsic ";
        for (size_t i = 0; i < extras.estimates.size(); ++i) {
          out << (i ? " and " : "") << Fixed(extras.estimates[i].max_correlation, 2) << " ("
              << spec.parameters[i].label << ", " << extras.estimates[i].correlated_with << ")";
        }
        if (!extras.determined) out << ". " << spec.undetermined;
        out << ".";
      }
    }
    out << "\n\n";
  }
  // Findings, in words, from the numbers above.
  out << "## The paper's findings, checked\n\n";
  const std::vector<std::string> paper_methods = PaperMethods(config, reference, runs);
  if (paper_methods.size() < config.methods.size()) {
    out << "On the paper's methods (";
    for (size_t i = 0; i < paper_methods.size(); ++i) out << (i ? ", " : "") << paper_methods[i];
    out << "); the others are beyond the paper.\n\n";
  }
  std::vector<std::string> nonlinear;
  for (const std::string& m : paper_methods) {
    if (m != "linear") nonlinear.push_back(m);
  }
  const bool has_linear =
      std::find(paper_methods.begin(), paper_methods.end(), "linear") != paper_methods.end();
  for (const TargetRun& run : runs) {
    const std::vector<MethodErrors> errors = InSampleErrors(run, paper_methods);
    if (has_linear) {
      const FindingResult worse = LinearWorse(errors);
      out << "- " << run.name
          << ": linear worse than every nonlinear method, Kruskal-Wallis p < 1e-6 in both "
          << "metrics: **" << (worse.holds ? "holds" : "does not hold") << "** (largest p "
          << FormatPValue(worse.p) << ").\n";
    }
    // Every pair of nonlinear methods, in both metrics; name the pairs that differ.
    const FindingResult alike = NonlinearAlike(errors);
    out << "- " << run.name
        << ": no significant difference among the nonlinear methods (p > 0.05): **"
        << (alike.holds ? "holds" : "does not hold") << "** ("
        << (alike.detail.empty() ? "smallest p " + FormatPValue(alike.p)
                                 : "differing: " + alike.detail)
        << ").\n";
    bool within = true;
    std::string worst;
    for (const std::string& m : nonlinear) {
      const std::optional<double> paper = reference.Table1(run.name, "mean", "orthogonal", m);
      if (!paper) continue;
      for (const char* metric : {"orthogonal", "beam"}) {
        const double ratio =
            100 * MeanError(run, m, metric, false) / *reference.Table1(run.name, "mean", metric, m);
        if (ratio < 0.5 || ratio > 2.0) {
          within = false;
          worst += " " + m + "/" + metric + " " + Fixed(ratio, 2);
        }
      }
    }
    if (reference.Table1(run.name, "mean", "orthogonal", "t")) {
      out << "- " << run.name << ": nonlinear means within a factor 2 of the paper's: **"
          << (within ? "holds" : "does not hold") << "**"
          << (within ? "" : " (" + worst.substr(1) + ")") << ".\n";
    }
  }
  if (config.table3_targets.size() == 2) {
    const TargetRun* a = nullptr;
    const TargetRun* b = nullptr;
    for (const TargetRun& run : runs) {
      if (run.name == config.table3_targets[0]) a = &run;
      if (run.name == config.table3_targets[1]) b = &run;
    }
    const FindingResult second_better =
        SecondBetter(InSampleErrors(*a, paper_methods), InSampleErrors(*b, paper_methods));
    const bool better = second_better.holds;
    const std::string& detail = second_better.detail;
    out << "- " << b->name << " better than " << a->name
        << " for every method in the orthogonal metric (Table 3): **"
        << (better ? "holds" : "does not hold") << "** (" << detail << ").\n";
  }
  if (!config.findings_map.empty()) {
    out << "- Where each finding holds beyond this setting (laser noise, points a pose, poses; "
           "both targets in every trial): `"
        << config.findings_map << "` (`findings.csv`, `findings.png`).\n";
  }
  out << "\n## Leave-one-pose-out mean errors (cm, orthogonal / beam)\n\n| target |";
  for (const std::string& m : config.methods) out << " " << m << " |";
  out << "\n|---|";
  for (size_t i = 0; i < config.methods.size(); ++i) out << "---|";
  out << "\n";
  for (const TargetRun& run : runs) {
    if (run.lopo.empty()) continue;
    out << "| " << run.name << " |";
    for (const std::string& m : config.methods) {
      out << " " << Fixed(100 * MeanError(run, m, "orthogonal", true), 2) << " / "
          << Fixed(100 * MeanError(run, m, "beam", true), 2) << " |";
    }
    out << "\n";
  }
  out << "\nIn-sample errors are what the paper reports. Leave-one-pose-out over in-sample mean "
         "(orthogonal):";
  for (const TargetRun& run : runs) {
    if (run.lopo.empty()) continue;
    out << " " << run.name << ":";
    for (const std::string& m : config.methods) {
      out << " " << m << " "
          << Fixed(MeanError(run, m, "orthogonal", true) / MeanError(run, m, "orthogonal", false),
                   2);
    }
    out << ";";
  }
  out << " a ratio above 1 is error the in-sample figure hides.\n";
  // rt and rt-ipopt minimise the same cost: where a fold's minima differ, say so.
  if (std::count(config.methods.begin(), config.methods.end(), "rt") &&
      std::count(config.methods.begin(), config.methods.end(), "rt-ipopt")) {
    for (const TargetRun& run : runs) {
      if (run.lopo.empty()) continue;
      const double a = MeanError(run, "rt", "orthogonal", true),
                   b = MeanError(run, "rt-ipopt", "orthogonal", true);
      if (std::abs(a - b) > 1e-4) {
        out << "\n"
            << run.name << ": leave-one-pose-out, `rt` and `rt-ipopt` differ (" << Fixed(100 * a, 2)
            << " vs " << Fixed(100 * b, 2)
            << " cm): in some folds the two solvers, which minimise the same cost, end in "
            << "different local minima, the sign of a flat, ill-conditioned cost (see the ground "
               "truth above).\n";
      }
    }
  }
  out << "\n";
  if (!config.notes.empty()) {
    out << "## What moved\n\n";
    for (const std::string& note : config.notes) out << note << "\n\n";
  }
  out << "## Files\n\n";
  if (any_truth) {
    const std::vector<ExtraColumn> columns = ExtraParameterColumns();
    out << "- `ground_truth_errors.csv`: `target,method,rot_err_deg,trans_err_mm"
        << ExtraErrorHeader(columns) << "`, each calibration against the simulator's truth";
    for (size_t c = 0; c < columns.size();) {
      const ExtraParametersSpec* spec = columns[c].spec;
      size_t n = 0;
      while (c < columns.size() && columns[c].spec == spec) ++c, ++n;
      out << (c == n ? " (" : "; ") << "the " << (c == columns.size() ? "last " : "")
          << CountWord(n) << " for methods that estimate " << spec->subject;
      if (c == columns.size()) out << ": found minus true)";
    }
    out << ".\n";
  }
  out << "- `errors.csv`: `target,method,metric,pose,point,error_m`, one row per laser "
         "point, "
         "method and metric (absolute error, the sample of every statistic); `errors_lopo.csv` "
         "likewise.\n"
         "- `table1.csv` / `.md` / `.tex`: Table 1; `table2.csv`: Kruskal-Wallis between methods; "
         "`table3.csv`: between targets (`*_lopo.*` for leave-one-pose-out).\n"
         "- `figure6.png` (box plots), `figure1_2.png` (RANSAC plane over the ROI cloud), "
         "`figure4.png` "
         "(raw laser points over the fitted line): `scripts/plot_figures.py`.\n"
         "- `run.yaml`: the resolved config, seeds and git revision (the only file that changes "
         "run to run).\n";
  return out.str();
}

}  // namespace lkcalib
