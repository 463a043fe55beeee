#include "experiments/study_report.hpp"

#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "experiments/atomic_file.hpp"
#include "experiments/study_plots.hpp"
#include "experiments/study_table.hpp"
#include "experiments/study_table_plots.hpp"
#include "experiments/yaml_json.hpp"

namespace sd {
namespace fs = std::filesystem;
using json = nlohmann::json;

const char* CellStatusName(CellStatus s) {
  switch (s) {
    case CellStatus::kPending:
      return "pending";
    case CellStatus::kRunning:
      return "running";
    case CellStatus::kDone:
      return "done";
    case CellStatus::kFailed:
      return "failed";
    case CellStatus::kInterrupted:
      return "interrupted";
  }
  return "?";
}

bool SummaryComplete(const json& summary) {
  if (!summary.is_object() || !summary.contains("aggregate") || !summary.contains("episodes")) return false;
  if (!summary["episodes"].is_array() || !summary.value("planned_episodes", json()).is_number_integer()) return false;
  return summary["episodes"].size() == summary["planned_episodes"].get<std::size_t>();
}

namespace {

void Flatten(const json& node, const std::string& prefix, CellState& state) {
  if (node.is_number()) {
    state.metrics[prefix] = node;
  } else if (node.is_object() && node.contains("mean") && node["mean"].is_number()) {
    state.metrics[prefix] = node["mean"];
    if (node.contains("std") && node["std"].is_number()) state.metrics_std[prefix] = node["std"];
  } else if (node.is_object()) {
    for (const auto& [k, v] : node.items()) Flatten(v, prefix.empty() ? k : prefix + "." + k, state);
  }
}

json Axes(const StudyConfig& s) {
  json axes = json::array();
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    for (const StudyAxis& a : s.groups[g].axes) {
      json values = json::array();
      for (const auto& v : a.values) values.push_back(YamlToJson(v));
      axes.push_back({{"key", a.key}, {"values", values}, {"zip_group", s.groups[g].zip ? json(g) : json()}});
    }
  }
  return axes;
}

json Agents(const StudyConfig& s) {
  std::vector<std::vector<std::string>> grids_of(s.agents.size());  // the grids each agent drives in
  for (const StudyGrid& g : s.grids)
    for (std::size_t i : g.agents) grids_of[i].push_back(g.name);
  json agents = json::array();
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    const StudyAgent& a = s.agents[i];
    agents.push_back({{"name", a.name},
                      {"agent", a.spec},
                      {"train", a.train_config},
                      {"from", a.from},
                      {"observation", a.observation.IsMap() ? YamlToJson(a.observation) : json()}});
    if (grids_of[i].size() == 1 && !grids_of[i][0].empty()) agents.back()["grid"] = grids_of[i][0];
  }
  return agents;
}

json Plots(const StudyConfig& s) {
  json plots = json::array();
  for (const StudyPlot& p : s.plots) plots.push_back({{"x", p.x}, {"metric", p.metric}});
  return plots;
}

}  // namespace

void ReadCellMetrics(const json& summary, CellState& state) {
  state.metrics = json::object();
  state.metrics_std = json::object();
  Flatten(summary.value("aggregate", json::object()), "", state);
}

json StudyJson(const StudyConfig& s, const std::vector<PreparedCell>& cells, const std::vector<CellState>& states,
               const std::string& fingerprint, const json& run) {
  json out = {{"study", s.name},
              {"file", fs::absolute(s.file).lexically_normal().string()},
              {"base", s.base_config},
              {"fingerprint", fingerprint},
              {"axes", Axes(s)},
              {"agents", Agents(s)},
              {"seeds", s.seeds},
              {"plots", Plots(s)},
              {"run", run}};
  out["heatmap"] = s.has_heatmap ? json{{"x", s.heatmap.x}, {"y", s.heatmap.y}, {"metric", s.heatmap.metric}} : json();
  json list = json::array();
  int done = 0, failed = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    json point = json::object();
    for (const auto& [key, value] : cells[i].cell.point) point[key] = YamlToJson(value);
    const CellState& st = states[i];
    done += st.status == CellStatus::kDone;
    failed += st.status == CellStatus::kFailed;
    list.push_back({{"name", cells[i].cell.name},
                    {"agent", s.agents[cells[i].cell.agent].name},
                    {"point", point},
                    {"status", CellStatusName(st.status)},
                    {"exit", st.exit},
                    {"metrics", st.metrics.is_null() ? json::object() : st.metrics},
                    {"metrics_std", st.metrics_std.is_null() ? json::object() : st.metrics_std},
                    {"wall_seconds", st.wall_seconds}});
    if (!st.training.is_null()) list.back()["training"] = st.training;
  }
  out["cells"] = list;
  out["progress"] = {{"cells", cells.size()}, {"done", done}, {"failed", failed}};
  out["paper"] = s.paper.IsMap() ? YamlToJson(s.paper) : json();
  out["table"] = json();
  if (s.table.given) {
    out["table"] = {{"rows_by", "agent"}, {"mean_over", s.table.mean_over}, {"std_over", s.table.std_over}};
    out["table"]["rows"] = StudyTableRows(out);
  }
  return out;
}

namespace {

std::string Number(const json& v) {
  if (v.is_number_integer()) return v.dump();  // counts
  char b[64];
  std::snprintf(b, sizeof b, "%.3f", v.get<double>());
  return b;
}

std::string ValueText(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// The metric columns of `agent`'s cells: DS, RC, IS first, then the others sorted.
std::vector<std::string> MetricColumns(const json& study, const std::string& agent) {
  std::vector<std::string> cols = {"driving_score", "route_completion", "infraction_score"};
  std::set<std::string> rest;
  for (const json& c : study["cells"])
    if (c["agent"] == agent)
      for (const auto& [k, v] : c["metrics"].items())
        if (k != cols[0] && k != cols[1] && k != cols[2]) rest.insert(k);
  cols.insert(cols.end(), rest.begin(), rest.end());
  return cols;
}

std::string MetricCell(const json& cell, const std::string& m) {
  if (!cell["metrics"].contains(m)) return "-";
  std::string s = Number(cell["metrics"][m]);
  if (cell["metrics_std"].contains(m)) s += " ± " + Number(cell["metrics_std"][m].get<double>());
  return s;
}

// The axes `agent`'s cells vary (with grids, an agent's grid may have fewer than the study).
std::vector<std::string> AxisColumns(const json& study, const std::string& agent) {
  std::vector<std::string> keys;
  for (const json& a : study["axes"]) {
    const std::string key = a["key"];
    for (const json& c : study["cells"])
      if (c["agent"] == agent && c["point"].contains(key)) {
        keys.push_back(key);
        break;
      }
  }
  return keys;
}

void AgentTable(std::ostringstream& md, const json& study, const json& agent_json) {
  const std::string agent = agent_json["name"];
  const std::vector<std::string> cols = MetricColumns(study, agent), axes = AxisColumns(study, agent);
  md << "## " << agent;
  if (agent_json.contains("grid")) md << " (grid " << agent_json["grid"].get<std::string>() << ")";
  md << "\n\n|";
  for (const std::string& a : axes) md << " " << a << " |";
  for (const std::string& c : cols) md << " " << c << " |";
  md << " status |\n|";
  for (std::size_t i = 0; i < axes.size() + cols.size() + 1; ++i) md << "---|";
  md << "\n";
  for (const json& c : study["cells"]) {
    if (c["agent"] != agent) continue;
    md << "|";
    for (const std::string& a : axes) md << " " << ValueText(c["point"].value(a, json("-"))) << " |";
    for (const std::string& m : cols) md << " " << MetricCell(c, m) << " |";
    md << " " << c["status"].get<std::string>() << " |\n";
  }
  md << "\n";
}

}  // namespace

std::string StudyMarkdown(const json& study, const std::vector<std::string>& images) {
  std::ostringstream md;
  const json& p = study["progress"];
  md << "# sumodrive study: " << study["study"].get<std::string>()
     << "\n\n- study file: " << study["file"].get<std::string>()
     << "\n- base config: " << study["base"].get<std::string>() << "\n- cells: " << p["done"] << " done, "
     << p["failed"] << " failed, of " << p["cells"]
     << "\n- scores are means over all episodes of a cell, ± the std over seeds\n\n";
  md << StudyTableMarkdown(study);
  for (const json& a : study["agents"]) AgentTable(md, study, a);
  for (const std::string& img : images) md << "![" << img << "](" << img << ")\n\n";
  return md.str();
}

void WriteStudyReport(const std::string& out_dir, const json& study) {
  WriteFileAtomic((fs::path(out_dir) / "study.json").string(), study.dump(2) + "\n");
  std::vector<std::string> images = WriteStudyPlots(out_dir, study);
  for (const std::string& name : WriteStudyTablePlots(out_dir, study)) images.push_back(name);
  WriteFileAtomic((fs::path(out_dir) / "study.md").string(), StudyMarkdown(study, images));
}

}  // namespace sd
