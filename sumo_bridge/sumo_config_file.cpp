#include "sumo_bridge/sumo_config_file.hpp"

#include <cmath>
#include <filesystem>
#include <pugixml.hpp>
#include <stdexcept>

#include "core/config_error.hpp"

namespace sd {
namespace fs = std::filesystem;
namespace {

// The value of option `name` wherever the file puts it (<input><net-file value=.../>).
std::string Option(const pugi::xml_document& doc, const char* name) {
  const pugi::xpath_node n = doc.select_node((std::string("//") + name).c_str());
  return n ? n.node().attribute("value").value() : "";
}

// A comma or space separated list of files, each resolved against `dir` and checked.
std::vector<std::string> Files(const std::string& value, const fs::path& dir, const std::string& file,
                               const char* option) {
  std::vector<std::string> out;
  std::string item;
  auto flush = [&] {
    if (item.empty()) return;
    fs::path p(item);
    if (p.is_relative()) p = dir / p;
    if (!fs::is_regular_file(p))
      throw ConfigError(file, option, "'" + item + "' not found (looked for " + p.string() + ")",
                        "give a path relative to the .sumocfg's folder");
    out.push_back(fs::weakly_canonical(p).string());
    item.clear();
  };
  for (char ch : value) {
    if (ch == ',' || ch == ' ' || ch == '\t' || ch == '\n') {
      flush();
    } else {
      item += ch;
    }
  }
  flush();
  return out;
}

}  // namespace

SumoConfigFile ReadSumoConfigFile(const std::string& file) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_file(file.c_str());
  if (!r)
    throw ConfigError(file, "sumocfg", std::string("cannot read it as XML: ") + r.description(),
                      "give a SUMO configuration (.sumocfg)");
  if (!doc.child("configuration") && !doc.child("sumoConfiguration"))
    throw ConfigError(file, "configuration", "no <configuration> element: not a SUMO configuration file");
  const fs::path dir = fs::absolute(file).parent_path();
  SumoConfigFile c;
  c.file = file;
  const std::vector<std::string> nets = Files(Option(doc, "net-file"), dir, file, "net-file");
  if (nets.size() > 1) throw ConfigError(file, "net-file", "expected one network, got " + std::to_string(nets.size()));
  if (!nets.empty()) c.net_file = nets.front();
  c.route_files = Files(Option(doc, "route-files"), dir, file, "route-files");
  c.additional_files = Files(Option(doc, "additional-files"), dir, file, "additional-files");
  const std::string begin = Option(doc, "begin");
  if (!begin.empty()) {
    try {
      std::size_t used = 0;
      c.begin = std::stod(begin, &used);
      if (used != begin.size() || !std::isfinite(c.begin) || c.begin < 0) throw std::invalid_argument(begin);
    } catch (const std::exception&) {
      throw ConfigError(file, "begin", "expected a time >= 0 in s, got '" + begin + "'",
                        "e.g. <begin value=\"3600\"/>");
    }
    c.has_begin = true;
  }
  return c;
}

}  // namespace sd
