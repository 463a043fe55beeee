#include "experiments/study_cell_config.hpp"

#include <filesystem>

#include "core/config_error.hpp"
#include "experiments/experiment_config.hpp"
#include "experiments/yaml_reader.hpp"

namespace sd {
namespace fs = std::filesystem;

void SetKeyPath(YAML::Node root, const std::string& key, const YAML::Node& value, const std::string& file,
                const std::string& study_key) {
  YAML::Node node = root;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty())
      throw ConfigError(file, study_key, "'" + key + "' is not a key path", "e.g. traffic.yellow_scale");
    if (node.IsDefined() && !node.IsNull() && !node.IsMap())
      throw ConfigError(file, study_key, "'" + key + "' runs through a value that is not a section of the config");
    if (dot == std::string::npos) {
      node[part] = YAML::Clone(value);
      return;
    }
    YAML::Node child = node[part];
    node.reset(child);
    start = dot + 1;
  }
}

namespace {

// `node` (a string path) made absolute against `dir` when relative.
void Absolute(YAML::Node node, const std::string& dir, bool network) {
  if (!node || !node.IsScalar()) return;
  const std::string v = node.Scalar();
  const bool is_path = !network || v.find('/') != std::string::npos || (v.size() > 8 && v.ends_with(".net.xml"));
  if (is_path && fs::path(v).is_relative()) node = (fs::path(dir) / v).lexically_normal().string();
}

// The config as the reader sees it, checked; ConfigError as the reader throws it.
void CheckWithReader(const YAML::Node& config, const std::string& file) {
  YamlReader y(YAML::Clone(config), file);
  ReadExperimentConfig(y);
  y.RejectUnused();
}

YAML::Node LoadYaml(const std::string& file) {
  LoadExperimentConfig(file);  // the file's own errors name the file
  YAML::Node root = YAML::LoadFile(file);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  MakePathsAbsolute(root, fs::absolute(file).parent_path().string());
  return root;
}

// The study key of axis `key` in `grid` (axes.<key> or the grid's), `key` when none.
std::string StudyKey(const StudyGrid& grid, const std::string& key) {
  for (const auto& g : grid.groups)
    for (const auto& a : g.axes)
      if (a.key == key) return a.study_key;
  return key;
}

// Whether axis `key` of `grid` is a score_axes: axis.
bool IsScoreAxis(const StudyGrid& grid, const std::string& key) {
  for (const auto& g : grid.groups)
    for (const auto& a : g.axes)
      if (a.key == key) return a.score_only;
  return false;
}

// `base` with the study's and the grid's `set:`, `point`'s values, the agent's observation
// overrides and the grid's (else the study's) seeds. A scoring config (`scoring`) also gets the
// score_set: values, the score_axes: values and the seeds; a training config gets neither.
YAML::Node Derive(const StudyConfig& s, const StudyGrid& grid, const YAML::Node& base, const StudyAgent& agent,
                  const AxisPoint& point, bool scoring) {
  YAML::Node c = YAML::Clone(base);
  for (const auto& [key, value] : s.set) SetKeyPath(c, key, value, s.file, "set." + key);
  for (const auto& [key, value] : grid.set) SetKeyPath(c, key, value, s.file, grid.prefix + "set." + key);
  for (const auto& [key, value] : scoring ? s.score_set : decltype(s.score_set)())
    SetKeyPath(c, key, value, s.file, "score_set." + key);
  for (const auto& [key, value] : scoring ? grid.score_set : decltype(grid.score_set)())
    SetKeyPath(c, key, value, s.file, grid.prefix + "score_set." + key);
  for (const auto& [key, value] : point)
    if (scoring || !IsScoreAxis(grid, key)) SetKeyPath(c, key, value, s.file, StudyKey(grid, key));
  if (agent.observation.IsMap())  // its model paths resolve against the study file too
    for (const auto& kv : agent.observation)
      SetKeyPath(c, "observation." + kv.first.as<std::string>(), kv.second, s.file, agent.name + ".observation");
  MakePathsAbsolute(c, fs::absolute(s.file).parent_path().string());
  const std::vector<int>& chosen = grid.seeds.empty() ? s.seeds : grid.seeds;
  if (scoring && !chosen.empty()) c["seeds"] = chosen;
  return c;
}

// Checks `config`; a rejection becomes a ConfigError of the study file naming `study_key`.
void CheckAs(const YAML::Node& config, const StudyConfig& s, const std::string& study_key, const std::string& what) {
  try {
    CheckWithReader(config, s.file);
  } catch (const ConfigError& e) {
    throw ConfigError(s.file, study_key,
                      what + " is rejected by the experiment config reader: '" + e.key() + "': " + e.problem(),
                      e.hint().empty() ? "check the key path and the value's type" : e.hint());
  }
}

// The agent whose training `agent` scores: the row named by its `from:`, else itself.
const StudyAgent& TrainingAgent(const StudyConfig& s, const StudyAgent& agent) {
  if (agent.from.empty()) return agent;
  for (const StudyAgent& a : s.agents)
    if (a.name == agent.from) return a;
  return agent;  // LoadStudyConfig checked every from: names a training row
}

// Each `set:` value alone, each axis value alone, then each agent's overrides alone: errors
// name the value's key in the study file, the axis or the agent.
void CheckEachValue(const StudyConfig& s, const YAML::Node& base) {
  const StudyAgent plain{"", "autopilot", YAML::Node(), "", ""};
  StudyConfig bare = s;
  bare.set.clear();
  bare.score_set.clear();
  for (const auto& item : s.set) {
    StudyGrid one;  // this value alone (push_back, not `= {item}`: assigning a YAML::Node rewrites the node it shares)
    one.set.push_back(item);
    CheckAs(Derive(bare, one, base, plain, {}, true), s, "set." + item.first,
            "value '" + AxisValueText(item.second) + "'");
  }
  for (const auto& item : s.score_set) {
    StudyGrid one;
    one.score_set.push_back(item);
    CheckAs(Derive(bare, one, base, plain, {}, true), s, "score_set." + item.first,
            "value '" + AxisValueText(item.second) + "'");
  }
  for (const StudyGrid& grid : StudyGrids(s)) {
    for (const auto& item : grid.set) {
      StudyGrid one;
      one.set.push_back(item);
      CheckAs(Derive(s, one, base, plain, {}, true), s, grid.prefix + "set." + item.first,
              "value '" + AxisValueText(item.second) + "'");
    }
    for (const auto& item : grid.score_set) {
      StudyGrid one;
      one.score_set.push_back(item);
      CheckAs(Derive(s, one, base, plain, {}, true), s, grid.prefix + "score_set." + item.first,
              "value '" + AxisValueText(item.second) + "'");
    }
    for (const auto& g : grid.groups)
      for (const auto& a : g.axes)
        for (const YAML::Node& v : a.values)
          CheckAs(Derive(s, grid, base, plain, {{a.key, v}}, true), s, a.study_key, "value '" + AxisValueText(v) + "'");
    for (std::size_t j = 0; j < grid.agents.size(); ++j)
      if (s.agents[grid.agents[j]].observation.IsMap())
        CheckAs(Derive(s, grid, base, s.agents[grid.agents[j]], {}, true), s,
                grid.prefix + "agents[" + std::to_string(j) + "].observation", "the observation override");
  }
}

}  // namespace

void MakePathsAbsolute(YAML::Node config, const std::string& dir) {
  if (!config.IsMap()) return;
  for (const char* section : {"", "scenario"}) {
    YAML::Node sec = *section ? config[section] : config;
    if (!sec || !sec.IsMap()) continue;
    Absolute(sec["network"], dir, true);
    Absolute(sec["routes_file"], dir, false);
  }
  YAML::Node obs = config["observation"];
  if (obs && obs.IsMap() && obs["models"] && obs["models"].IsMap())
    for (auto kv : obs["models"]) Absolute(kv.second, dir, false);
}

std::vector<PreparedCell> PrepareStudyCells(const StudyConfig& s) {
  const YAML::Node base = LoadYaml(s.base_config);
  CheckEachValue(s, base);
  std::vector<PreparedCell> cells;
  const std::vector<StudyGrid> grids = StudyGrids(s);
  for (const StudyCell& cell : ExpandStudy(s)) {
    const StudyAgent& agent = s.agents[cell.agent];
    const StudyGrid& grid = grids[cell.grid];
    PreparedCell p{cell, Derive(s, grid, base, agent, cell.point, true), YAML::Node(), ""};
    CheckAs(p.config, s, "axes", "cell " + cell.name);
    const StudyAgent& trainer = TrainingAgent(s, agent);  // `from:` rows train as their row does
    if (trainer.trains()) {
      p.train_config = Derive(s, grid, LoadYaml(trainer.train_config), trainer, cell.point, false);
      CheckAs(p.train_config, s, "agents[" + std::to_string(cell.agent) + "].train", "training config of " + cell.name);
      p.trainer = trainer.name;
    }
    cells.push_back(std::move(p));
  }
  return cells;
}

}  // namespace sd
