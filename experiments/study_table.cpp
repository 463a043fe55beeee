#include "experiments/study_table.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

namespace sd {
using json = nlohmann::json;

namespace {

// The cells of `agent` grouped by their values of the std_over axes, in order of appearance.
std::vector<std::pair<json, std::vector<json>>> Groups(const json& study, const std::string& agent) {
  std::vector<std::pair<json, std::vector<json>>> groups;
  std::map<std::string, std::size_t> index;
  for (const json& c : study["cells"]) {
    if (c["agent"] != agent) continue;
    json key = json::object();
    for (const json& k : study["table"]["std_over"])
      if (c["point"].contains(k.get<std::string>())) key[k.get<std::string>()] = c["point"][k.get<std::string>()];
    const auto [it, fresh] = index.emplace(key.dump(), groups.size());
    if (fresh) groups.push_back({key, {}});
    groups[it->second].second.push_back(c);
  }
  return groups;
}

// The episode-weighted mean of each table metric over `cells`, or null unless all are done.
json GroupMetrics(const std::vector<json>& cells) {
  json out = json::object();
  for (const char* m : kTableMetrics) {
    double sum = 0, weight = 0;
    for (const json& c : cells) {
      if (c["status"] != "done" || !c["metrics"].contains(m)) return json();
      const double w = c["metrics"].contains("episodes") ? c["metrics"]["episodes"].get<double>() : 1.0;
      sum += w * c["metrics"][m].get<double>();
      weight += w;
    }
    out[m] = weight > 0 ? sum / weight : 0.0;
  }
  return out;
}

std::string Fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

std::string PaperValue(const json& study, const std::string& agent, const char* metric) {
  const json& p = study.value("paper", json());
  if (!p.is_object() || !p.contains(agent) || !p[agent].contains(metric)) return "-";
  const json& v = p[agent][metric];
  return v.is_string() ? v.get<std::string>() : v.dump();
}

std::string AxisNames(const json& list) {
  std::string out;
  for (const json& k : list) out += (out.empty() ? "" : ", ") + k.get<std::string>();
  return out.empty() ? "-" : out;
}

}  // namespace

json StudyTableRows(const json& study) {
  json rows = json::array();
  for (const json& a : study["agents"]) {
    const std::string agent = a["name"];
    json row = {{"agent", agent}, {"per_value", json::array()}, {"metrics", json::object()}};
    std::map<std::string, std::vector<double>> values;
    const auto groups = Groups(study, agent);
    for (const auto& [key, cells] : groups) {
      const json m = GroupMetrics(cells);
      row["per_value"].push_back({{"point", key}, {"metrics", m}});
      for (const char* name : kTableMetrics)
        if (m.is_object()) values[name].push_back(m[name].get<double>());
    }
    row["values"] = groups.size();
    row["values_done"] = values[kTableMetrics[0]].size();
    for (const auto& [name, v] : values) {
      double mean = 0, var = 0;
      for (double x : v) mean += x / static_cast<double>(v.size());
      for (double x : v) var += (x - mean) * (x - mean) / static_cast<double>(v.size());
      if (!v.empty()) row["metrics"][name] = {{"mean", mean}, {"std", std::sqrt(var)}};
    }
    if (!groups.empty()) rows.push_back(row);
  }
  return rows;
}

std::string StudyTableMarkdown(const json& study) {
  if (!study.value("table", json()).is_object()) return "";
  const json& t = study["table"];
  const bool paper = study.value("paper", json()).is_object();
  std::ostringstream md;
  md << "## Table: DS, RC, IS per agent\n\nPer value of " << AxisNames(t["std_over"])
     << " the mean over all episodes of its cells (over " << AxisNames(t["mean_over"])
     << "), then the mean ± std (population) over those values; `n/N`: values with every cell done.\n\n"
     << "| agent | n/N | DS | RC | IS |" << (paper ? " paper DS | paper RC | paper IS |" : "") << "\n|"
     << (paper ? "---|---|---|---|---|---|---|---|" : "---|---|---|---|---|") << "\n";
  for (const json& r : t["rows"]) {
    md << "| " << r["agent"].get<std::string>() << " | " << r["values_done"] << "/" << r["values"] << " |";
    for (const char* m : kTableMetrics)
      md << " "
         << (r["metrics"].contains(m) ? Fmt(r["metrics"][m]["mean"]) + " ± " + Fmt(r["metrics"][m]["std"])
                                      : std::string("-"))
         << " |";
    if (paper)
      for (const char* m : kTableMetrics) md << " " << PaperValue(study, r["agent"], m) << " |";
    md << "\n";
  }
  md << "\n";
  return md.str();
}

}  // namespace sd
