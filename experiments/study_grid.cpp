#include "experiments/study_grid.hpp"

#include <map>

#include "core/config_error.hpp"

namespace sd {

std::vector<AxisPoint> ExpandAxes(const std::vector<StudyAxisGroup>& groups) {
  std::vector<AxisPoint> points = {{}};
  for (const StudyAxisGroup& g : groups) {
    std::vector<AxisPoint> next;
    for (const AxisPoint& p : points) {
      for (std::size_t i = 0; i < g.size(); ++i) {
        AxisPoint q = p;
        for (const StudyAxis& a : g.axes) q.emplace_back(a.key, a.values[i]);
        next.push_back(std::move(q));
      }
    }
    points = std::move(next);
  }
  return points;
}

std::string AxisValueText(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << value;
  return e.c_str();
}

std::string SanitizeName(const std::string& text) {
  std::string out = text;
  for (char& c : out) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == '=' || c == '-';
    if (!ok) c = '_';
  }
  return out;
}

namespace {

// The short name of each axis: its last key component, or the whole path when two axes share it.
std::map<std::string, std::string> ShortNames(const std::vector<StudyAxisGroup>& groups) {
  std::map<std::string, int> count;
  std::map<std::string, std::string> names;
  auto last = [](const std::string& key) { return key.substr(key.rfind('.') + 1); };
  for (const auto& g : groups)
    for (const auto& a : g.axes) ++count[last(a.key)];
  for (const auto& g : groups)
    for (const auto& a : g.axes) names[a.key] = count[last(a.key)] > 1 ? a.key : last(a.key);
  return names;
}

}  // namespace

std::vector<StudyCell> ExpandStudy(const StudyConfig& study) {
  const std::vector<StudyGrid> grids = StudyGrids(study);
  std::vector<StudyCell> cells;
  std::map<std::string, std::size_t> seen;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const std::vector<AxisPoint> points = ExpandAxes(grids[g].groups);
    const std::map<std::string, std::string> short_names = ShortNames(grids[g].groups);
    for (std::size_t a : grids[g].agents) {
      for (const AxisPoint& p : points) {
        std::string name = (grids[g].name.empty() ? "" : grids[g].name + "__") + study.agents[a].name;
        for (const auto& [key, value] : p) name += "__" + short_names.at(key) + "=" + AxisValueText(value);
        name = SanitizeName(name);
        if (seen.count(name))
          throw ConfigError(study.file, "axes", "two cells would both be named '" + name + "'",
                            "use values that differ in letters, digits or . _ = -");
        seen[name] = cells.size();
        cells.push_back({name, a, p, g});
      }
    }
  }
  return cells;
}

}  // namespace sd
