#include "bindings/config_overrides.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>

#include "core/config_error.hpp"
#include "experiments/route_set.hpp"
#include "experiments/yaml_reader.hpp"

namespace sd::python {
namespace fs = std::filesystem;

namespace {

// `over` merged into `base` in place: mappings key by key, anything else replaced.
void Merge(YAML::Node base, const YAML::Node& over) {
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    YAML::Node slot = base[key];
    if (kv.second.IsMap() && slot.IsMap())
      Merge(slot, kv.second);
    else
      base[key] = YAML::Clone(kv.second);
  }
}

YAML::Node ParseOverrides(const std::string& file, const std::string& overrides) {
  YAML::Node over;
  try {
    over = YAML::Load(overrides.empty() ? "{}" : overrides);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, "overrides", std::string("not YAML: ") + e.what(), "pass keyword arguments of values");
  }
  if (!over.IsMap() && !over.IsNull())
    throw ConfigError(file, "overrides", "expected a mapping of config keys",
                      "e.g. make(cfg, traffic={'vehicles': 10})");
  return over;
}

}  // namespace

ExperimentConfig LoadConfigWithOverrides(const std::string& file, const std::string& overrides) {
  { YamlReader check(file); }  // a missing file, bad YAML or a key given twice, named
  YAML::Node root = YAML::LoadFile(file);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  const YAML::Node over = ParseOverrides(file, overrides);
  if (over.IsMap()) Merge(root, over);
  YamlReader y(root, file);
  ExperimentConfig c = ReadExperimentConfig(y);
  y.RejectUnused();
  return c;
}

EnvConfig EnvConfigFor(const ExperimentConfig& config, const std::string& termination) {
  EnvConfig env = config.env;
  if (termination == "leaderboard")
    env.monitors = DefaultLeaderboardMonitors();
  else if (termination != "training")
    throw ConfigError("make()", "termination", "expected training or leaderboard, got '" + termination + "'",
                      "training ends episodes as ROACH's training does, leaderboard as `sumodrive batch`");
  return env;
}

std::vector<std::string> RouteIds(const ExperimentConfig& config) {
  const RouteSource& src = config.routes;
  std::vector<std::string> ids;
  if (src.random_count > 0) {
    const std::string prefix = fs::path(config.network).stem().stem().string() + "_random_";
    for (int i = 0; i < src.random_count; ++i) ids.push_back(prefix + std::to_string(i));
  } else {
    for (const RouteSpec& spec : SelectedRouteSpecs(config)) ids.push_back(spec.id);
  }
  if (src.limit >= 0 && static_cast<int>(ids.size()) > src.limit) ids.resize(src.limit);
  return ids;
}

}  // namespace sd::python
