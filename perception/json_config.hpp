// JsonConfig: typed reads with defaults from one model's config object (the YAML `model:`
// section converted to JSON, or the copy stored in a checkpoint), remembering which keys were
// read so that an unknown key is refused by name. Errors are ConfigError naming the source
// (file), the dotted key and what was expected.
#pragma once

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace sd {

class JsonConfig {
 public:
  // `source`: where the object came from (a config file or checkpoint path), for messages;
  // `prefix`: the dotted path of `object` in that file (e.g. "model").
  JsonConfig(nlohmann::json object, std::string source, std::string prefix = "model");

  // Absent keys leave `value` unchanged; a value of the wrong type is a ConfigError.
  void Read(const std::string& key, double& value);
  void Read(const std::string& key, int& value);
  void Read(const std::string& key, bool& value);
  void Read(const std::string& key, std::string& value);
  void Read(const std::string& key, std::vector<double>& value);
  void Read(const std::string& key, std::vector<int>& value);
  void Read(const std::string& key, std::vector<std::string>& value);
  // The raw value of `key` (null when absent), marked as read.
  nlohmann::json Raw(const std::string& key);
  // A sub-object (e.g. "rig"); absent gives an empty object.
  nlohmann::json Object(const std::string& key);
  // ConfigError naming the first key that no Read touched.
  void RejectUnused() const;

  const std::string& source() const { return source_; }
  std::string Path(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

 private:
  template <class T>
  void ReadAs(const std::string& key, T& value, const char* expected);

  nlohmann::json object_;
  std::string source_, prefix_;
  std::set<std::string> used_;
};

// Throws ConfigError("checkpoint `path`: <what> is <theirs>, this model has <ours>") when the
// two JSON values differ; `what` names the key.
void RequireSame(const nlohmann::json& ours, const nlohmann::json& theirs, const std::string& what,
                 const std::string& checkpoint_path);

}  // namespace sd
