#include "core/config_error.hpp"

namespace sd {
namespace {
std::string Compose(const std::string& file, const std::string& key, const std::string& problem,
                    const std::string& hint) {
  std::string msg;
  if (!file.empty()) msg += file;
  if (!key.empty()) msg += (msg.empty() ? "" : ": ") + std::string("'") + key + "'";
  msg += (msg.empty() ? "" : ": ") + problem;
  if (!hint.empty()) msg += " (" + hint + ")";
  return msg;
}
}  // namespace

ConfigError::ConfigError(std::string file, std::string key, std::string problem, std::string hint)
    : std::runtime_error(Compose(file, key, problem, hint)),
      file_(std::move(file)),
      key_(std::move(key)),
      problem_(std::move(problem)),
      hint_(std::move(hint)) {}

}  // namespace sd
