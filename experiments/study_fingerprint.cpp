#include "experiments/study_fingerprint.hpp"

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "experiments/run_fingerprint.hpp"
#include "experiments/yaml_json.hpp"

#ifndef SD_VERSION
#define SD_VERSION "0"
#endif

namespace sd {

std::string StudyFingerprint(const StudyConfig& study, const std::vector<PreparedCell>& cells) {
  nlohmann::json agents = nlohmann::json::array();
  for (const StudyAgent& a : study.agents) {
    std::string bytes;
    if (a.spec.rfind("ppo:", 0) == 0) {
      std::ifstream in(a.spec.substr(4), std::ios::binary);
      bytes = std::string(std::istreambuf_iterator<char>(in), {});
    }
    agents.push_back({{"name", a.name}, {"agent", a.spec}, {"agent_hash", StableHash(bytes)}});
  }
  nlohmann::json list = nlohmann::json::array();
  for (const PreparedCell& c : cells)
    list.push_back({{"name", c.cell.name},
                    {"agent", c.cell.agent},
                    {"config", YamlToJson(c.config)},
                    {"train", c.trains() ? YamlToJson(c.train_config) : nlohmann::json()}});
  const nlohmann::json canonical = {{"agents", agents}, {"cells", list}, {"version", SD_VERSION}};
  return StableHash(canonical.dump());
}

}  // namespace sd
