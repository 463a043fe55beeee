#include "experiments/network_fixes.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/config_error.hpp"
#include "experiments/yaml_reader.hpp"
#include "sumo_bridge/network_check.hpp"

namespace sd {
namespace fs = std::filesystem;
namespace {

constexpr int kProblemsListed = 8;  // in the error message; the rest are counted

// FNV-1a of the file's bytes: the patched copy's name, so an edited net gets a new copy.
std::uint64_t ContentHash(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::uint64_t h = 1469598103934665603ull;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) h = (h ^ static_cast<unsigned char>(buf[i])) * 1099511628211ull;
    if (!in) break;
  }
  return h;
}

std::string NetStem(const std::string& net_file) {
  std::string name = fs::path(net_file).filename().string();
  if (name.ends_with(".net.xml")) name.resize(name.size() - 8);
  return name;
}

[[noreturn]] void RefuseNetwork(const std::string& net_file, const NetworkCheck& check) {
  std::ostringstream what;
  what << check.problems.size() << " feature(s) SUMO 1.15 cannot load or run";
  if (check.newer_format) what << " (the net was written by a newer SUMO: net version " << check.version << ")";
  for (std::size_t i = 0; i < check.problems.size() && i < kProblemsListed; ++i)
    what << "\n  " << check.problems[i].where << ": " << check.problems[i].problem << " (fix: " << check.problems[i].fix
         << ")";
  if (check.problems.size() > kProblemsListed)
    what << "\n  ... and " << check.problems.size() - kProblemsListed << " more";
  throw ConfigError(net_file, check.problems.front().where, what.str(),
                    "fix the net, or set `scenario: {network_fixes: true}` in the config to drive a patched copy");
}

std::string PatchedCopy(const std::string& net_file, std::vector<std::string>* changes) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(ContentHash(net_file)));
  const fs::path dir = fs::temp_directory_path() / "sumodrive-fixed-nets";
  fs::create_directories(dir);
  const fs::path out = dir / (NetStem(net_file) + "-" + hex + ".net.xml");
  *changes = FixNetwork(net_file, out.string());  // the same bytes whoever writes it
  return out.string();
}

}  // namespace

void CheckConfigNetwork(YamlReader& y, ExperimentConfig& c) {
  bool fixes = false;
  if (!y.Read("scenario.network_fixes", fixes)) y.Read("network_fixes", fixes);
  const NetworkCheck check = CheckNetwork(c.network);
  if (check.problems.empty()) return;
  if (!fixes) RefuseNetwork(c.network, check);
  c.network_fixes.original = c.network;
  c.network = c.env.net_file = PatchedCopy(c.network, &c.network_fixes.changes);
}

void RecordNetworkFixes(const ExperimentConfig& c, const std::string& out_dir) {
  if (c.network_fixes.changes.empty()) return;
  const fs::path copy = fs::path(out_dir) / (NetStem(c.network_fixes.original) + ".fixed.net.xml");
  const fs::path tmp = copy.string() + ".tmp";
  fs::copy_file(c.network, tmp, fs::copy_options::overwrite_existing);
  fs::rename(tmp, copy);
  std::fprintf(stderr, "sumodrive: network_fixes: %s needed %zu change(s); driving the patched copy %s\n",
               c.network_fixes.original.c_str(), c.network_fixes.changes.size(), copy.c_str());
  for (const std::string& change : c.network_fixes.changes) std::fprintf(stderr, "  %s\n", change.c_str());
}

nlohmann::json NetworkFixesJson(const ExperimentConfig& c, const std::string& out_dir) {
  const fs::path copy = fs::path(out_dir) / (NetStem(c.network_fixes.original) + ".fixed.net.xml");
  return {{"original", c.network_fixes.original}, {"patched", copy.string()}, {"changes", c.network_fixes.changes}};
}

}  // namespace sd
