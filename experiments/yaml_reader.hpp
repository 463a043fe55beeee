// YamlReader: typed, path-addressed reads from one YAML config file that remember which
// keys were read, so the assembled config can reject every key that no part used
// (naming it). Errors are ConfigError with the file, the key and what was expected: a key
// given twice in one mapping, `~` or a list where a value goes, a value or a list where a
// section goes, are refused by name.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

namespace sd {

class YamlReader {
 public:
  // Parses `file`; ConfigError when missing, a folder, not YAML or with a key given twice.
  explicit YamlReader(const std::string& file);
  YamlReader(const YAML::Node& root, std::string file);

  const std::string& file() const { return file_; }
  // Folder of the file: relative paths in the config resolve against it.
  std::string dir() const;

  // `path` is dotted ("traffic.vehicles"). Absent keys leave `value` unchanged.
  bool Read(const std::string& path, double& value);
  bool Read(const std::string& path, int& value);
  bool Read(const std::string& path, bool& value);
  bool Read(const std::string& path, std::string& value);
  bool Read(const std::string& path, std::vector<std::string>& value);
  bool Read(const std::string& path, std::vector<int>& value);
  bool Has(const std::string& path) const;
  // Keys of a map node (marks the map itself as used); empty when absent.
  std::vector<std::string> Keys(const std::string& path);
  // Marks a subtree as consumed without reading it.
  void Consume(const std::string& path);
  // ConfigError naming the first key nobody read.
  void RejectUnused() const;

 private:
  YAML::Node Find(const std::string& path) const;
  template <class T>
  bool ReadScalar(const std::string& path, T& value, const char* expected);
  void CollectLeaves(const YAML::Node& node, const std::string& prefix, std::vector<std::string>& out) const;
  // What an unread leaf is: "unknown config key", or a section given a value (asked_ under it).
  void RejectLeaf(const std::string& leaf) const;

  std::string file_;
  YAML::Node root_;
  std::set<std::string> used_;
  mutable std::set<std::string> asked_;  // every path looked up (sections: their keys' prefix)
};

}  // namespace sd
