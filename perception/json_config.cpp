#include "perception/json_config.hpp"

#include "core/config_error.hpp"

namespace sd {
using nlohmann::json;

JsonConfig::JsonConfig(json object, std::string source, std::string prefix)
    : object_(std::move(object)), source_(std::move(source)), prefix_(std::move(prefix)) {
  if (object_.is_null()) object_ = json::object();
  if (!object_.is_object())
    throw ConfigError(source_, prefix_, "expected a mapping of keys, got " + object_.dump(),
                      "write the model's keys under `" + prefix_ + ":`");
}

template <class T>
void JsonConfig::ReadAs(const std::string& key, T& value, const char* expected) {
  used_.insert(key);
  auto it = object_.find(key);
  if (it == object_.end() || it->is_null()) return;
  try {
    value = it->get<T>();
  } catch (const json::exception&) {
    throw ConfigError(source_, Path(key), std::string("expected ") + expected + ", got " + it->dump());
  }
}

void JsonConfig::Read(const std::string& key, double& value) {
  used_.insert(key);
  auto it = object_.find(key);
  if (it == object_.end() || it->is_null()) return;
  if (!it->is_number()) throw ConfigError(source_, Path(key), "expected a number, got " + it->dump());
  value = it->get<double>();
}
void JsonConfig::Read(const std::string& key, int& value) {
  used_.insert(key);
  auto it = object_.find(key);
  if (it == object_.end() || it->is_null()) return;
  if (!it->is_number_integer()) throw ConfigError(source_, Path(key), "expected an integer, got " + it->dump());
  value = it->get<int>();
}
void JsonConfig::Read(const std::string& key, bool& value) { ReadAs(key, value, "true or false"); }
void JsonConfig::Read(const std::string& key, std::string& value) { ReadAs(key, value, "a string"); }
void JsonConfig::Read(const std::string& key, std::vector<double>& value) { ReadAs(key, value, "a list of numbers"); }
void JsonConfig::Read(const std::string& key, std::vector<int>& value) { ReadAs(key, value, "a list of integers"); }
void JsonConfig::Read(const std::string& key, std::vector<std::string>& value) {
  ReadAs(key, value, "a list of strings");
}

json JsonConfig::Raw(const std::string& key) {
  used_.insert(key);
  auto it = object_.find(key);
  return it == object_.end() ? json() : *it;
}

json JsonConfig::Object(const std::string& key) {
  used_.insert(key);
  auto it = object_.find(key);
  if (it == object_.end() || it->is_null()) return json::object();
  if (!it->is_object()) throw ConfigError(source_, Path(key), "expected a mapping, got " + it->dump());
  return *it;
}

void JsonConfig::RejectUnused() const {
  for (auto it = object_.begin(); it != object_.end(); ++it)
    if (!used_.count(it.key()))
      throw ConfigError(source_, Path(it.key()), "unknown key",
                        "check the spelling; experiments/configs/README.md lists the keys");
}

void RequireSame(const json& ours, const json& theirs, const std::string& what, const std::string& checkpoint_path) {
  if (ours == theirs) return;
  throw ConfigError(checkpoint_path, what,
                    "the checkpoint has " + theirs.dump() + ", this model expects " + ours.dump(),
                    "use a checkpoint trained for this model, or the model config it was trained with");
}

}  // namespace sd
