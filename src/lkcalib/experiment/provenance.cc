#include "lkcalib/experiment/provenance.h"

#include <ceres/version.h>
#include <pcl/pcl_config.h>
#include <png.h>

#include <Eigen/Core>
#include <boost/version.hpp>
#include <ctime>
#include <sstream>

#include "lkcalib/common/version.h"
#include "lkcalib/io/yaml_fields.h"
#ifdef LKCALIB_HAVE_EMBREE
#include <embree3/rtcore_config.h>
#endif

namespace lkcalib {
namespace {

void EmitIndented(const YAML::Node& node, const std::string& indent, std::ostringstream* out) {
  YAML::Emitter emitter;
  emitter << node;
  std::istringstream in(emitter.c_str());
  std::string line;
  while (std::getline(in, line)) *out << indent << line << "\n";
}

}  // namespace

std::string LibraryVersions() {
  std::ostringstream out;
  out << "Ceres " << CERES_VERSION_STRING << ", Eigen " << EIGEN_WORLD_VERSION << "."
      << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION << ", PCL " << PCL_VERSION_PRETTY
      << ", libpng " << PNG_LIBPNG_VER_STRING << ", Boost " << BOOST_VERSION / 100000 << "."
      << BOOST_VERSION / 100 % 1000 << "." << BOOST_VERSION % 100;
#ifdef LKCALIB_HAVE_EMBREE
  out << ", Embree " << RTC_VERSION_STRING;
#endif
  return out.str();
}

std::string FormatReportRunYaml(const std::string& command, const std::string& config_path,
                                const std::string& resolved_key, const YAML::Node& resolved) {
  YAML::Node run(YAML::NodeType::Map);
  run["command"] = command;
  run["lkcalib"] = VersionLine();
  run["libraries"] = LibraryVersions();
  run["config"] = LoadYamlFile(config_path);
  run[resolved_key] = resolved;
  YAML::Emitter emitter;
  emitter << run;
  return std::string("# How this folder was made; the only file that changes from run to run.\n") +
         emitter.c_str() + "\n";
}

std::string FormatRunYaml(const ExperimentConfig& config, const std::string& command,
                          const std::vector<YAML::Node>& resolved_sim_configs) {
  std::ostringstream run;
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof(date), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  run << "command: \"" << command << "\"\ndate: " << date
      << "\nlkcalib_version: " << kLkcalibVersion << "\ngit_revision: " << kLkcalibGitRevision
      << "   # of the source tree when the build was configured\nlibraries: \"" << LibraryVersions()
      << "\"\n";
  run << "config:   # " << config.path << ", as parsed, every default filled in\n";
  run << "  format: lkcalib-experiment/1\n  methods: [";
  for (size_t i = 0; i < config.methods.size(); ++i) run << (i ? ", " : "") << config.methods[i];
  run << "]\n  extraction: " << FormatExtractionOptions(config.extraction) << "\n";
  run << "  leave_one_pose_out: " << (config.leave_one_pose_out ? "true" : "false") << "\n";
  run << "  table3: [";
  for (size_t i = 0; i < config.table3_targets.size(); ++i)
    run << (i ? ", " : "") << config.table3_targets[i];
  run << "]\n  figure_pose: " << config.figure_pose << "\n";
  run << "  reference: \"" << config.reference << "\"\n";
  run << "  notes: " << config.notes.size() << "   # paragraphs, in README.md\n";
  run << "  findings_map: \"" << config.findings_map << "\"\n";
  run << "  targets:\n";
  for (size_t i = 0; i < config.targets.size(); ++i) {
    const TargetSpec& spec = config.targets[i];
    run << "    - name: " << spec.name << "\n";
    if (!spec.simulate.empty()) {
      run << "      simulate: " << spec.simulate << "\n";
      if (spec.overlay.IsDefined() && !spec.overlay.IsNull()) {
        run << "      overlay:\n";
        EmitIndented(spec.overlay, "        ", &run);
      }
      const YAML::Node& resolved = resolved_sim_configs.at(i);
      run << "      seed: " << resolved["seed"].as<std::string>() << "\n";
      run << "      resolved_config:   # every key as the simulator parsed it\n";
      EmitIndented(resolved, "        ", &run);
    } else {
      run << "      dataset: " << spec.dataset << "\n";
    }
  }
  run << "seeds: {laser_line_ransac: " << config.extraction.line.seed
      << ", solvers: none (deterministic)}\n";
  return run.str();
}

}  // namespace lkcalib
