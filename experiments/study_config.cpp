#include "experiments/study_config.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "core/config_error.hpp"
#include "experiments/data_dir.hpp"

namespace sd {
namespace fs = std::filesystem;

namespace {

const std::set<std::string> kStudyKeys = {"name",    "base",  "set",   "axes",      "zip",        "agents", "seeds",
                                          "heatmap", "plots", "grids", "score_set", "score_axes", "table",  "paper"};
const std::set<std::string> kGridKeys = {"name", "set", "axes", "zip", "agents", "seeds", "score_set", "score_axes"};
const std::set<std::string> kAgentKeys = {"name", "agent", "observation", "train", "from"};

std::string Dir(const std::string& file) { return fs::absolute(file).parent_path().string(); }

std::string Absolute(const std::string& base_dir, const std::string& path) {
  fs::path p(path);
  if (p.is_relative()) p = fs::path(base_dir) / p;
  return p.lexically_normal().string();
}

// `what` as a T, or ConfigError naming `key`.
template <class T>
T As(const std::string& file, const std::string& key, const YAML::Node& node, const char* expected) {
  try {
    if (node.IsScalar()) return node.as<T>();
  } catch (const YAML::Exception&) {
  }
  throw ConfigError(file, key, std::string("expected ") + expected);
}

StudyAxis ReadAxis(const std::string& file, const std::string& study_key, const std::string& key,
                   const YAML::Node& values) {
  if (!values.IsSequence())
    throw ConfigError(file, study_key, "expected a list of values", "e.g. " + key + ": [1.0, 0.5]");
  if (values.size() == 0) throw ConfigError(file, study_key, "the axis has no values", "give at least one value");
  StudyAxis axis{key, {}, study_key};
  std::set<std::string> seen;
  for (const YAML::Node& v : values) {
    const std::string text = YAML::Dump(v);
    if (!seen.insert(text).second) throw ConfigError(file, study_key, "value '" + text + "' is given twice");
    axis.values.push_back(YAML::Clone(v));
  }
  return axis;
}

// `set:` (or `score_set:`, `name`) of `root` (the study or a grid, its keys prefixed with `prefix`).
void ReadSet(const std::string& file, const YAML::Node& root, const std::string& prefix,
             std::vector<std::pair<std::string, YAML::Node>>& out, const char* name = "set") {
  const YAML::Node set = root[name];
  if (set && !set.IsMap()) throw ConfigError(file, prefix + name, "expected a map of config key paths to values");
  for (const auto& kv : set) out.emplace_back(kv.first.as<std::string>(), YAML::Clone(kv.second));
}

void ReadAxes(const std::string& file, const YAML::Node& root, const std::string& prefix,
              std::vector<StudyAxisGroup>& groups) {
  for (const std::string name : {"axes", "score_axes"}) {
    const YAML::Node axes = root[name];
    if (axes && !axes.IsMap())
      throw ConfigError(file, prefix + name, "expected a map of config key paths to value lists");
    for (const auto& kv : axes) {
      const std::string key = kv.first.as<std::string>();
      groups.push_back({{ReadAxis(file, prefix + name + "." + key, key, kv.second)}, false});
      groups.back().axes.back().score_only = name == "score_axes";
    }
  }
  const YAML::Node zip = root["zip"];
  if (zip && !zip.IsSequence())
    throw ConfigError(file, prefix + "zip", "expected a list of groups (maps of key: values)");
  for (std::size_t g = 0; zip && g < zip.size(); ++g) {
    const std::string gkey = prefix + "zip[" + std::to_string(g) + "]";
    if (!zip[g].IsMap() || zip[g].size() == 0) throw ConfigError(file, gkey, "expected a map of key: [values]");
    StudyAxisGroup group{{}, true};
    for (const auto& kv : zip[g]) {
      const std::string key = kv.first.as<std::string>();
      group.axes.push_back(ReadAxis(file, gkey + "." + key, key, kv.second));
      if (group.axes.back().values.size() != group.axes.front().values.size())
        throw ConfigError(file, gkey + "." + key,
                          "has " + std::to_string(group.axes.back().values.size()) + " values but " +
                              group.axes.front().key + " has " + std::to_string(group.axes.front().values.size()),
                          "values of a zip group go together: give each key as many");
    }
    groups.push_back(group);
  }
  std::set<std::string> keys;
  for (const auto& g : groups)
    for (const auto& a : g.axes)
      if (!keys.insert(a.key).second) throw ConfigError(file, a.study_key, "this key path is an axis twice");
}

// ppo:CKPT with CKPT relative to the study file's folder, the working folder or the data folder.
std::string ResolveCheckpoint(const StudyConfig& s, const std::string& key, const std::string& spec) {
  const std::string path = spec.substr(4);
  if (path.empty())
    throw ConfigError(s.file, key, "ppo: needs a checkpoint path", "e.g. ppo:experiments/models/agent_ppo.pt");
  std::vector<fs::path> tried = {Absolute(Dir(s.file), path)};
  if (fs::path(path).is_relative()) tried.push_back(fs::absolute(path).lexically_normal());
  if (fs::path(path).is_relative()) tried.push_back(DataPath(path));
  std::string looked;
  for (const fs::path& p : tried) {
    if (fs::is_regular_file(p)) return "ppo:" + fs::weakly_canonical(p).string();
    looked += (looked.empty() ? "" : ", ") + p.string();
  }
  throw ConfigError(s.file, key, "checkpoint '" + path + "' does not exist (looked for " + looked + ")",
                    "name an existing .pt, e.g. ppo:experiments/models/agent_ppo.pt");
}

StudyAgent ReadAgent(const StudyConfig& s, const YAML::Node& node, const std::string& key) {
  StudyAgent a;
  if (node.IsScalar()) {
    a.spec = node.as<std::string>();
  } else if (node.IsMap()) {
    for (const auto& kv : node)
      if (!kAgentKeys.count(kv.first.as<std::string>()))
        throw ConfigError(s.file, key + "." + kv.first.as<std::string>(), "unknown agent key",
                          "use name, agent, observation, train, from");
    if (node["agent"]) a.spec = As<std::string>(s.file, key + ".agent", node["agent"], "autopilot or ppo:CKPT");
    if (node["name"]) a.name = As<std::string>(s.file, key + ".name", node["name"], "a name");
    if (node["from"]) a.from = As<std::string>(s.file, key + ".from", node["from"], "the name of a training row");
    if (node["train"])
      a.train_config = Absolute(Dir(s.file), As<std::string>(s.file, key + ".train", node["train"], "a config path"));
    if (node["observation"]) {
      if (!node["observation"].IsMap())
        throw ConfigError(s.file, key + ".observation", "expected a map of channel: source",
                          "e.g. {stop_zone: gt_binary}");
      a.observation = YAML::Clone(node["observation"]);
    }
  } else {
    throw ConfigError(s.file, key, "expected autopilot, ppo:CKPT or {name, agent, observation, train}");
  }
  if (!a.from.empty()) {
    if (!a.spec.empty() || !a.train_config.empty())
      throw ConfigError(s.file, key + ".from", "give from alone, without agent or train",
                        "from: names the training row whose checkpoint this agent scores");
    if (a.name.empty()) throw ConfigError(s.file, key + ".name", "an agent with from: needs a name:");
  } else if (!a.train_config.empty()) {
    if (!fs::is_regular_file(a.train_config))
      throw ConfigError(s.file, key + ".train", "training config '" + a.train_config + "' does not exist");
    if (!a.spec.empty())
      throw ConfigError(s.file, key, "give either agent or train, not both", "train: makes the agent");
    if (a.name.empty()) a.name = "trained";
  } else if (a.spec == "autopilot") {
    if (a.name.empty()) a.name = "autopilot";
  } else if (a.spec.rfind("ppo:", 0) == 0) {
    a.spec = ResolveCheckpoint(s, key + ".agent", a.spec);
    if (a.name.empty()) a.name = fs::path(a.spec.substr(4)).stem().string();
  } else {
    throw ConfigError(s.file, key + ".agent", "unknown agent '" + a.spec + "'",
                      "use autopilot, ppo:CKPT or train: CONFIG");
  }
  return a;
}

bool SameAgent(const StudyAgent& a, const StudyAgent& b) {
  return a.spec == b.spec && a.train_config == b.train_config && a.from == b.from &&
         YAML::Dump(a.observation) == YAML::Dump(b.observation);
}

// Appends `a` to s.agents, or finds the same agent of another grid (one name, one agent);
// its index goes to `indices`.
void AddAgent(StudyConfig& s, StudyAgent a, const std::string& key, std::vector<std::size_t>& indices) {
  std::size_t i = 0;
  while (i < s.agents.size() && s.agents[i].name != a.name) ++i;
  const bool in_grid = std::find(indices.begin(), indices.end(), i) != indices.end();
  if (i < s.agents.size() && (in_grid || !SameAgent(s.agents[i], a)))
    throw ConfigError(s.file, key + ".name", "agent name '" + a.name + "' is used twice",
                      in_grid ? "give each agent its own name:"
                              : "an agent name in several grids must name the same agent and observation");
  if (i == s.agents.size()) s.agents.push_back(std::move(a));
  indices.push_back(i);
}

// The agents of `root` (the study or a grid) added to s.agents, their indices to `indices`.
void ReadAgents(const YAML::Node& root, const std::string& prefix, StudyConfig& s, std::vector<std::size_t>& indices) {
  const YAML::Node agents = root["agents"];
  if (!agents) {
    AddAgent(s, {"autopilot", "autopilot", YAML::Node(), "", ""}, prefix + "agents", indices);
    return;
  }
  if (!agents.IsSequence() || agents.size() == 0)
    throw ConfigError(s.file, prefix + "agents", "expected a non-empty list", "e.g. agents: [autopilot]");
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const std::string key = prefix + "agents[" + std::to_string(i) + "]";
    AddAgent(s, ReadAgent(s, agents[i], key), key, indices);
  }
}

std::vector<int> ReadSeeds(const std::string& file, const YAML::Node& root, const std::string& prefix) {
  std::vector<int> seeds;
  if (!root["seeds"]) return seeds;
  try {
    seeds = root["seeds"].as<std::vector<int>>();
  } catch (const YAML::Exception&) {
    throw ConfigError(file, prefix + "seeds", "expected a list of integers", "e.g. seeds: [0, 1, 2]");
  }
  if (seeds.empty()) throw ConfigError(file, prefix + "seeds", "expected at least one seed");
  return seeds;
}

// Adds `grid`'s axes to the study's union of axes (values merged, in order of appearance).
void MergeAxes(StudyConfig& s, const StudyGrid& grid) {
  for (const StudyAxisGroup& g : grid.groups)
    for (const StudyAxis& a : g.axes) {
      StudyAxis* known = nullptr;
      for (auto& sg : s.groups)
        for (auto& sa : sg.axes)
          if (sa.key == a.key) known = &sa;
      if (!known) {
        s.groups.push_back({{a}, false});
        continue;
      }
      for (const YAML::Node& v : a.values) {
        bool seen = false;
        for (const YAML::Node& k : known->values) seen = seen || YAML::Dump(k) == YAML::Dump(v);
        if (!seen) known->values.push_back(v);
      }
    }
}

// A grid name: letters, digits, . _ - only (it starts its cells' folder names).
std::string SanitizeGridName(const std::string& file, const std::string& key, const std::string& name) {
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-')
      throw ConfigError(file, key, "grid name '" + name + "' has a character other than letters, digits, . _ -");
  if (name.empty()) throw ConfigError(file, key, "a grid name cannot be empty");
  return name;
}

// `grids:`: each a map of name, set, axes, zip, agents, seeds; the top level is a grid too when
// it has axes or agents.
void ReadGrids(const YAML::Node& root, StudyConfig& s) {
  const YAML::Node grids = root["grids"];
  if (!grids.IsSequence() || grids.size() == 0)
    throw ConfigError(s.file, "grids", "expected a non-empty list of {name, set, axes, zip, agents, seeds}");
  if (root["axes"] || root["zip"] || root["score_axes"] || root["agents"]) {
    StudyGrid top;
    top.groups = s.groups;
    for (std::size_t i = 0; i < s.agents.size(); ++i) top.agents.push_back(i);
    s.grids.push_back(top);
  } else {
    s.agents.clear();  // the implicit autopilot of a file without agents:
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < grids.size(); ++i) {
    const std::string prefix = "grids[" + std::to_string(i) + "].";
    const YAML::Node g = grids[i];
    if (!g.IsMap() || !g["name"]) throw ConfigError(s.file, prefix + "name", "each grid needs a name:");
    for (const auto& kv : g)
      if (!kGridKeys.count(kv.first.as<std::string>()))
        throw ConfigError(s.file, prefix + kv.first.as<std::string>(), "unknown grid key",
                          "use name, set, axes, zip, agents, seeds");
    StudyGrid grid;
    grid.prefix = prefix;
    grid.name =
        SanitizeGridName(s.file, prefix + "name", As<std::string>(s.file, prefix + "name", g["name"], "a name"));
    if (!names.insert(grid.name).second) throw ConfigError(s.file, prefix + "name", "grid name used twice");
    ReadSet(s.file, g, prefix, grid.set);
    ReadSet(s.file, g, prefix, grid.score_set, "score_set");
    ReadAxes(s.file, g, prefix, grid.groups);
    ReadAgents(g, prefix, s, grid.agents);
    grid.seeds = ReadSeeds(s.file, g, prefix);
    s.grids.push_back(std::move(grid));
  }
  s.groups.clear();
  for (const StudyGrid& grid : s.grids) MergeAxes(s, grid);
}

// `value` (named by `key`) is one of the study's axes.
const StudyAxis& CheckIsAxis(const StudyConfig& s, const std::string& key, const std::string& value) {
  const StudyAxis* axis = s.FindAxis(value);
  if (!axis) throw ConfigError(s.file, key, "'" + value + "' is not an axis of the study", "name one of axes: or zip:");
  return *axis;
}

// An axis key path named by `key` whose values are all numbers.
void CheckNumericAxis(const StudyConfig& s, const std::string& key, const std::string& value) {
  const StudyAxis* axis = &CheckIsAxis(s, key, value);
  for (const YAML::Node& v : axis->values) {
    try {
      v.as<double>();
    } catch (const YAML::Exception&) {
      throw ConfigError(s.file, key, "axis '" + value + "' has a value that is not a number: " + YAML::Dump(v),
                        "plots need numeric axes");
    }
  }
}

void ReadPlots(const YAML::Node& root, StudyConfig& s) {
  if (const YAML::Node h = root["heatmap"]) {
    if (!h.IsMap() || !h["x"] || !h["y"] || !h["metric"] || h.size() != 3)
      throw ConfigError(s.file, "heatmap", "expected {x: AXIS, y: AXIS, metric: KEY}");
    s.has_heatmap = true;
    s.heatmap = {As<std::string>(s.file, "heatmap.x", h["x"], "an axis key path"),
                 As<std::string>(s.file, "heatmap.y", h["y"], "an axis key path"),
                 As<std::string>(s.file, "heatmap.metric", h["metric"], "a metric name")};
    CheckIsAxis(s, "heatmap.x", s.heatmap.x);  // any values: numbers sorted, others in order
    CheckIsAxis(s, "heatmap.y", s.heatmap.y);
  }
  const YAML::Node plots = root["plots"];
  if (plots && !plots.IsSequence()) throw ConfigError(s.file, "plots", "expected a list of {x: AXIS, metric: KEY}");
  for (std::size_t i = 0; plots && i < plots.size(); ++i) {
    const std::string key = "plots[" + std::to_string(i) + "]";
    const YAML::Node p = plots[i];
    if (!p.IsMap() || !p["x"] || !p["metric"] || p.size() != 2)
      throw ConfigError(s.file, key, "expected {x: AXIS, metric: KEY}");
    s.plots.push_back({As<std::string>(s.file, key + ".x", p["x"], "an axis key path"),
                       As<std::string>(s.file, key + ".metric", p["metric"], "a metric name")});
    CheckNumericAxis(s, key + ".x", s.plots.back().x);
  }
}

// Every `from:` names a training row of the study.
void ResolveFrom(const StudyConfig& s) {
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    const StudyAgent& a = s.agents[i];
    if (a.from.empty()) continue;
    const auto it =
        std::find_if(s.agents.begin(), s.agents.end(), [&](const StudyAgent& b) { return b.name == a.from; });
    if (it == s.agents.end() || !it->trains())
      throw ConfigError(
          s.file, "agents (" + a.name + ").from",
          "'" + a.from + "' is not " + (it == s.agents.end() ? "an agent" : "a training row") + " of the study",
          "name an agent given with train: CONFIG");
  }
}

// A list of axis key paths at `key` of `node` (absent: none).
std::vector<std::string> AxisList(const StudyConfig& s, const YAML::Node& node, const std::string& key) {
  std::vector<std::string> out;
  if (!node) return out;
  if (!node.IsSequence()) throw ConfigError(s.file, key, "expected a list of axis key paths", "e.g. [ppo.seed]");
  for (std::size_t i = 0; i < node.size(); ++i) {
    out.push_back(As<std::string>(s.file, key + "[" + std::to_string(i) + "]", node[i], "an axis key path"));
    CheckIsAxis(s, key + "[" + std::to_string(i) + "]", out.back());
  }
  return out;
}

// `table: {rows: agent, mean_over: [...], std_over: [...]}`.
void ReadTable(const YAML::Node& root, StudyConfig& s) {
  const YAML::Node t = root["table"];
  if (!t) return;
  if (!t.IsMap()) throw ConfigError(s.file, "table", "expected {rows: agent, mean_over: [AXIS], std_over: [AXIS]}");
  for (const auto& kv : t)
    if (kv.first.as<std::string>() != "rows" && kv.first.as<std::string>() != "mean_over" &&
        kv.first.as<std::string>() != "std_over")
      throw ConfigError(s.file, "table." + kv.first.as<std::string>(), "unknown table key",
                        "use rows, mean_over, std_over");
  if (t["rows"] && As<std::string>(s.file, "table.rows", t["rows"], "agent") != "agent")
    throw ConfigError(s.file, "table.rows", "expected agent (one row per agent)");
  s.table.given = true;
  s.table.mean_over = AxisList(s, t["mean_over"], "table.mean_over");
  s.table.std_over = AxisList(s, t["std_over"], "table.std_over");
  for (const std::string& k : s.table.std_over)
    if (std::find(s.table.mean_over.begin(), s.table.mean_over.end(), k) != s.table.mean_over.end())
      throw ConfigError(s.file, "table.std_over", "axis '" + k + "' is in mean_over too", "name each axis once");
}

// `paper: {agent: {driving_score: V, route_completion: V, infraction_score: V}}` (V as printed).
void ReadPaper(const YAML::Node& root, StudyConfig& s) {
  const YAML::Node p = root["paper"];
  if (!p) return;
  if (!p.IsMap()) throw ConfigError(s.file, "paper", "expected a map of agent: {driving_score: V, ...}");
  for (const auto& kv : p) {
    const std::string agent = kv.first.as<std::string>(), key = "paper." + agent;
    if (std::none_of(s.agents.begin(), s.agents.end(), [&](const StudyAgent& a) { return a.name == agent; }))
      throw ConfigError(s.file, key, "'" + agent + "' is not an agent of the study", "use the agents' names");
    if (!kv.second.IsMap()) throw ConfigError(s.file, key, "expected {driving_score: V, route_completion: V, ...}");
    for (const auto& m : kv.second) {
      const std::string metric = m.first.as<std::string>();
      if (metric != "driving_score" && metric != "route_completion" && metric != "infraction_score")
        throw ConfigError(s.file, key + "." + metric, "unknown metric",
                          "use driving_score, route_completion, infraction_score");
      As<std::string>(s.file, key + "." + metric, m.second, "a number or a text such as '0.778 ± 0.192'");
    }
  }
  s.paper = YAML::Clone(p);
}

YAML::Node LoadRoot(const std::string& file) {
  if (!fs::is_regular_file(file))
    throw ConfigError(file, "", "study file not found", "check the path given to --config");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, "line " + std::to_string(e.mark.line + 1), "not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(file, "", "a study file must be a YAML mapping", "see experiments/studies/");
  for (const auto& kv : root)
    if (!kStudyKeys.count(kv.first.as<std::string>()))
      throw ConfigError(file, kv.first.as<std::string>(), "unknown study key",
                        "use name, base, set, axes, zip, score_set, score_axes, agents, seeds, heatmap, plots, "
                        "grids, table, paper");
  return root;
}

}  // namespace

std::vector<StudyGrid> StudyGrids(const StudyConfig& study) {
  if (!study.grids.empty()) return study.grids;
  StudyGrid all;
  all.groups = study.groups;
  for (std::size_t i = 0; i < study.agents.size(); ++i) all.agents.push_back(i);
  return {all};
}

const StudyAxis* StudyConfig::FindAxis(const std::string& key) const {
  for (const auto& g : groups)
    for (const auto& a : g.axes)
      if (a.key == key) return &a;
  return nullptr;
}

StudyConfig LoadStudyConfig(const std::string& file) {
  const YAML::Node root = LoadRoot(file);
  StudyConfig s;
  s.file = file;
  s.name = root["name"] ? As<std::string>(file, "name", root["name"], "a name") : fs::path(file).stem().string();
  if (!root["base"])
    throw ConfigError(file, "base", "missing", "name the experiment config, e.g. base: ../configs/smoke.yaml");
  s.base_config = Absolute(Dir(file), As<std::string>(file, "base", root["base"], "a config path"));
  if (!fs::is_regular_file(s.base_config))
    throw ConfigError(file, "base", "experiment config '" + s.base_config + "' does not exist",
                      "paths are relative to the study file's folder");
  ReadSet(file, root, "", s.set);
  ReadSet(file, root, "", s.score_set, "score_set");
  ReadAxes(file, root, "", s.groups);
  std::vector<std::size_t> top_agents;
  ReadAgents(root, "", s, top_agents);
  s.seeds = ReadSeeds(file, root, "");
  if (root["grids"]) ReadGrids(root, s);
  ResolveFrom(s);
  ReadPlots(root, s);
  ReadTable(root, s);
  ReadPaper(root, s);
  return s;
}

}  // namespace sd
