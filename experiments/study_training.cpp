#include "experiments/study_training.hpp"

#include <fstream>
#include <map>
#include <sstream>

#include "experiments/atomic_file.hpp"
#include "experiments/run_fingerprint.hpp"
#include "experiments/study_grid.hpp"
#include "experiments/yaml_json.hpp"

namespace sd {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// <trainer>[__<key>=<value>...] over the cell's axes that are not score axes.
std::string TrainingStem(const StudyConfig& s, const PreparedCell& c) {
  std::string name = c.trainer;
  for (const auto& [key, value] : c.cell.point) {
    const StudyAxis* axis = s.FindAxis(key);
    if (axis && axis->score_only) continue;
    name += "__" + key.substr(key.rfind('.') + 1) + "=" + AxisValueText(value);
  }
  return SanitizeName(name);
}

// The env_steps column of the last row of train_log.csv (0 when there is none).
long long LastEnvSteps(const fs::path& csv) {
  std::ifstream in(csv);
  std::string header, line, last;
  if (!std::getline(in, header)) return 0;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<std::string> names, values;
  for (std::stringstream h(header); std::getline(h, line, ',');) names.push_back(line);
  for (std::stringstream v(last); std::getline(v, line, ',');) values.push_back(line);
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i)
    if (names[i] == "env_steps") return std::stoll(values[i]);
  return 0;
}

}  // namespace

StudyTrainingPlan PlanTrainings(const StudyConfig& s, const std::vector<PreparedCell>& cells) {
  StudyTrainingPlan plan;
  std::map<std::string, int> by_hash;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    plan.of_cell.push_back(-1);
    if (!cells[i].trains()) continue;
    const std::string hash = StableHash(YamlToJson(cells[i].train_config).dump());
    auto [it, fresh] = by_hash.emplace(hash, static_cast<int>(plan.trainings.size()));
    if (fresh)
      plan.trainings.push_back({TrainingStem(s, cells[i]) + "__" + hash.substr(0, 8), hash, cells[i].train_config, {}});
    plan.trainings[it->second].cells.push_back(i);
    plan.of_cell.back() = it->second;
  }
  return plan;
}

fs::path TrainingDir(const std::string& out_dir, const StudyTraining& t) {
  return fs::path(out_dir) / "trainings" / t.name;
}

json ReadTrainingDone(const std::string& out_dir, const StudyTraining& t) {
  std::ifstream in(TrainingDir(out_dir, t) / "done.json");
  if (!in) return json();
  const json done = json::parse(in, nullptr, false);
  if (!done.is_object() || done.value("exit", -1) != 0 || done.value("config_hash", "") != t.hash) return json();
  if (!fs::is_regular_file(TrainingDir(out_dir, t) / done.value("checkpoint", ""))) return json();
  return done;
}

json WriteTrainingDone(const std::string& out_dir, const StudyTraining& t, double wall_seconds) {
  const fs::path dir = TrainingDir(out_dir, t);
  const std::string checkpoint = fs::exists(dir / "train" / "best.pt") ? "train/best.pt" : "train/last.pt";
  const json done = {{"exit", 0},
                     {"config_hash", t.hash},
                     {"steps", LastEnvSteps(dir / "train" / "train_log.csv")},
                     {"wall_seconds", wall_seconds},
                     {"checkpoint", checkpoint}};
  WriteFileAtomic((dir / "done.json").string(), done.dump(2) + "\n");
  return done;
}

json TrainingRecord(const StudyTraining& t, const json& done) {
  json r = {{"name", t.name},
            {"path", "trainings/" + t.name},
            {"config_hash", t.hash},
            {"status", done.is_object() ? "done" : "pending"}};
  r["steps"] = done.is_object() ? done["steps"] : json();
  r["wall_seconds"] = done.is_object() ? done["wall_seconds"] : json();
  r["checkpoint"] = done.is_object() ? json("trainings/" + t.name + "/" + done.value("checkpoint", "")) : json();
  return r;
}

}  // namespace sd
