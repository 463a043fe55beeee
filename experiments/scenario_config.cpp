#include "experiments/scenario_config.hpp"

#include <cmath>
#include <filesystem>

#include "core/config_error.hpp"
#include "experiments/yaml_reader.hpp"
#include "sumo_bridge/sumo_config_file.hpp"

namespace sd {
namespace fs = std::filesystem;
namespace {

constexpr double kMaxBegin = 1e7;  // s (115 days): a scenario time, not a typo

// `key: [files]` resolved against the config's folder, each an existing file.
void ReadFiles(YamlReader& y, const std::string& key, std::vector<std::string>& files) {
  std::vector<std::string> given;
  if (!y.Read(key, given)) return;
  for (const std::string& f : given) {
    fs::path p(f);
    if (p.is_relative()) p = fs::path(y.dir()) / p;
    if (!fs::is_regular_file(p))
      throw ConfigError(y.file(), key, "'" + f + "' not found (looked for " + p.string() + ")",
                        "give SUMO files by paths relative to the config's folder");
    files.push_back(fs::weakly_canonical(p).string());
  }
}

}  // namespace

std::string ReadScenarioFiles(YamlReader& y, ExperimentConfig& c) {
  TrafficConfig& t = c.env.traffic;
  std::string net;
  if (y.Read("scenario.sumocfg", c.sumocfg)) {
    fs::path p(c.sumocfg);
    if (p.is_relative()) p = fs::path(y.dir()) / p;
    if (!fs::is_regular_file(p))
      throw ConfigError(y.file(), "scenario.sumocfg", "'" + c.sumocfg + "' not found (looked for " + p.string() + ")",
                        "give the .sumocfg by a path relative to the config's folder");
    c.sumocfg = fs::weakly_canonical(p).string();
    const SumoConfigFile scenario = ReadSumoConfigFile(c.sumocfg);
    net = scenario.net_file;
    t.route_files = scenario.route_files;
    t.additional_files = scenario.additional_files;
    t.begin = scenario.begin;
  }
  ReadFiles(y, "traffic.route_files", t.route_files);
  ReadFiles(y, "traffic.additional_files", t.additional_files);
  if (y.Read("scenario.begin", t.begin)) {
    CheckRange(y.file(), "scenario.begin", t.begin, 0, kMaxBegin, "s");
    if (std::abs(t.begin * 1000 - std::round(t.begin * 1000)) > 1e-6)
      throw ConfigError(y.file(), "scenario.begin", "expected a whole number of milliseconds (SUMO's clock counts ms)");
  }
  return net;
}

void ScenarioTrafficDefaults(YamlReader& y, TrafficConfig& t) {
  if (t.route_files.empty()) return;
  if (!y.Has("traffic.vehicles")) t.vehicles = 0;
  if (!y.Has("traffic.pedestrians")) t.pedestrians = 0;
}

}  // namespace sd
