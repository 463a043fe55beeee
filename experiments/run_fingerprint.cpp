#include "experiments/run_fingerprint.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "core/config_error.hpp"
#include "core/fnv_hash.hpp"
#include "experiments/yaml_json.hpp"

#ifndef SD_VERSION
#define SD_VERSION "0"
#endif

namespace sd {
namespace {

std::string FileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  return StableHash(std::string(std::istreambuf_iterator<char>(in), {}));
}

std::string ConfigHash(const ExperimentConfig& config) {
  nlohmann::json canonical = {{"network", config.network}};
  try {
    canonical["yaml"] = YamlToJson(YAML::LoadFile(config.file));
  } catch (const YAML::Exception& e) {
    throw ConfigError(config.file, "", std::string("cannot read it again: ") + e.what());
  }
  return StableHash(canonical.dump());
}

}  // namespace

std::string StableHash(const std::string& bytes) {
  const std::uint64_t h = Fnv1a(kFnv1aBasis, bytes.data(), bytes.size());
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

nlohmann::json RunFingerprint(const ExperimentConfig& config, const std::string& agent) {
  const bool ppo = agent.rfind("ppo:", 0) == 0;
  return {{"config", ConfigHash(config)},
          {"agent", agent},
          {"agent_hash", ppo ? FileHash(agent.substr(4)) : ""},
          {"version", SD_VERSION}};
}

std::string FingerprintDifference(const nlohmann::json& recorded, const nlohmann::json& now) {
  for (const char* what : {"config", "agent", "agent_hash", "version"}) {
    const std::string a = recorded.value(what, ""), b = now.value(what, "");
    if (a != b) return std::string(what) + " ('" + a + "' in the folder, '" + b + "' now)";
  }
  return "";
}

}  // namespace sd
