#include "experiments/yaml_reader.hpp"

#include <filesystem>
#include <sstream>

#include "core/config_error.hpp"

namespace sd {
namespace {
std::vector<std::string> Split(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  std::string p;
  while (std::getline(ss, p, '.')) parts.push_back(p);
  return parts;
}

std::string KindOf(const YAML::Node& n) {
  if (n.IsNull()) return "~ (null)";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "'" + n.Scalar() + "'";
}

// A mapping key as text; a key that is a list, a map or null is a ConfigError (found by
// fuzzing, tests/fuzz/config_reader_fuzz.cpp: yaml-cpp's bad conversion escaped).
std::string KeyName(const YAML::Node& key, const std::string& file, const std::string& where) {
  if (!key.IsScalar())
    throw ConfigError(file, where.empty() ? "(top level)" : where, "has a key that is not a name (a list, map or ~)",
                      "write keys as plain names, e.g. `vehicles: 30`");
  return key.Scalar();
}

// yaml-cpp keeps every pair of a mapping but finds the first: a key given twice would
// silently lose its second value.
void RejectDuplicateKeys(const YAML::Node& node, const std::string& prefix, const std::string& file) {
  if (node.IsSequence())
    for (const auto& item : node) RejectDuplicateKeys(item, prefix, file);
  if (!node.IsMap()) return;
  std::vector<std::pair<std::string, int>> seen;  // key, line (1-based)
  for (const auto& kv : node) {
    const std::string key = KeyName(kv.first, file, prefix);
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    const int line = kv.first.Mark().line + 1;
    for (const auto& [k, first_line] : seen)
      if (k == key)
        throw ConfigError(file, path,
                          "given twice (lines " + std::to_string(first_line) + " and " + std::to_string(line) + ")",
                          "keep one of them");
    seen.emplace_back(key, line);
    RejectDuplicateKeys(kv.second, path, file);
  }
}

}  // namespace

YamlReader::YamlReader(const std::string& file) : file_(file) {
  if (!std::filesystem::exists(file))
    throw ConfigError(file, "", "config file not found", "check the path given to --config");
  if (std::filesystem::is_directory(file))
    throw ConfigError(file, "", "is a folder, not a YAML config file", "give the path of a .yaml file");
  try {
    root_ = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, "line " + std::to_string(e.mark.line + 1), "not valid YAML: " + e.msg);
  }
  if (!root_.IsMap() && !root_.IsNull())
    throw ConfigError(file, "", "the config must be a YAML mapping of keys to values");
  RejectDuplicateKeys(root_, "", file);
}

YamlReader::YamlReader(const YAML::Node& root, std::string file) : file_(std::move(file)), root_(root) {
  RejectDuplicateKeys(root_, "", file_);
}

std::string YamlReader::dir() const { return std::filesystem::absolute(file_).parent_path().string(); }

YAML::Node YamlReader::Find(const std::string& path) const {
  asked_.insert(path);
  YAML::Node node = YAML::Clone(root_);
  for (const std::string& part : Split(path)) {
    if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    YAML::Node child = node[part];
    if (!child.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    node = child;
  }
  return node;
}

bool YamlReader::Has(const std::string& path) const {
  const YAML::Node n = Find(path);
  return n.IsDefined() && !n.IsNull();
}

template <class T>
bool YamlReader::ReadScalar(const std::string& path, T& value, const char* expected) {
  const YAML::Node n = Find(path);
  if (!n.IsDefined()) return false;
  used_.insert(path);
  if (!n.IsScalar())
    throw ConfigError(file_, path, std::string("expected ") + expected + ", got " + KindOf(n),
                      "give a value or remove the key for its default");
  try {
    value = n.as<T>();
  } catch (const YAML::Exception&) {
    throw ConfigError(file_, path, std::string("expected ") + expected + ", got '" + n.Scalar() + "'");
  }
  return true;
}

bool YamlReader::Read(const std::string& path, double& v) { return ReadScalar(path, v, "a number"); }
bool YamlReader::Read(const std::string& path, int& v) { return ReadScalar(path, v, "an integer"); }
bool YamlReader::Read(const std::string& path, bool& v) { return ReadScalar(path, v, "true or false"); }
bool YamlReader::Read(const std::string& path, std::string& v) { return ReadScalar(path, v, "a string"); }

bool YamlReader::Read(const std::string& path, std::vector<std::string>& v) {
  const YAML::Node n = Find(path);
  if (!n.IsDefined()) return false;
  used_.insert(path);
  if (n.IsNull()) throw ConfigError(file_, path, "expected a value or a list, got ~ (null)", "remove the key");
  if (n.IsScalar()) {
    v = {n.Scalar()};
    return true;
  }
  if (!n.IsSequence()) throw ConfigError(file_, path, "expected a list of strings");
  v.clear();
  for (const auto& x : n) {
    if (!x.IsScalar()) throw ConfigError(file_, path, "expected a list of strings");
    v.push_back(x.Scalar());
  }
  return true;
}

bool YamlReader::Read(const std::string& path, std::vector<int>& v) {
  const YAML::Node n = Find(path);
  if (!n.IsDefined()) return false;
  used_.insert(path);
  if (n.IsNull()) throw ConfigError(file_, path, "expected a list of integers, got ~ (null)", "remove the key");
  try {
    if (n.IsScalar()) {
      v = {n.as<int>()};
      return true;
    }
    if (!n.IsSequence()) throw ConfigError(file_, path, "expected a list of integers");
    v.clear();
    for (const auto& x : n) v.push_back(x.as<int>());
  } catch (const YAML::Exception&) {
    throw ConfigError(file_, path, "expected a list of integers");
  }
  return true;
}

std::vector<std::string> YamlReader::Keys(const std::string& path) {
  const YAML::Node n = path.empty() ? root_ : Find(path);
  std::vector<std::string> keys;
  if (!n.IsDefined() || n.IsNull()) return keys;
  if (!n.IsMap()) throw ConfigError(file_, path, "expected a mapping of keys to values");
  for (const auto& kv : n) keys.push_back(KeyName(kv.first, file_, path));
  return keys;
}

void YamlReader::Consume(const std::string& path) { used_.insert(path); }

void YamlReader::CollectLeaves(const YAML::Node& node, const std::string& prefix, std::vector<std::string>& out) const {
  if (!prefix.empty() && used_.count(prefix)) return;  // consumed as a whole
  if (node.IsMap() && node.size() > 0) {
    for (const auto& kv : node) {
      const std::string key = KeyName(kv.first, file_, prefix);
      CollectLeaves(kv.second, prefix.empty() ? key : prefix + "." + key, out);
    }
  } else if (!prefix.empty()) {
    out.push_back(prefix);
  }
}

void YamlReader::RejectUnused() const {
  std::vector<std::string> leaves;
  CollectLeaves(root_, "", leaves);
  if (!leaves.empty()) RejectLeaf(leaves.front());
}

void YamlReader::RejectLeaf(const std::string& leaf) const {
  const auto under = asked_.lower_bound(leaf + ".");
  if (under != asked_.end() && under->rfind(leaf + ".", 0) == 0)  // a section, given no mapping
    throw ConfigError(file_, leaf, "expected a mapping of keys to values (a section), got " + KindOf(Find(leaf)),
                      "e.g. " + *under + ": ...");
  throw ConfigError(file_, leaf, "unknown config key",
                    "remove it or check its spelling against experiments/configs/README.md");
}

}  // namespace sd
