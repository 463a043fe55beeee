#include "sumo_bridge/network_check.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <pugixml.hpp>
#include <sstream>

#include "core/config_error.hpp"

namespace sd {
namespace {

// SUMO 1.15's SUMOVehicleClass.cpp: the classes it knows, then the deprecated names it
// still accepts (measured: each loads with "Deprecated vehicle classes" only).
constexpr std::array<std::string_view, 36> kKnownClasses = {"ignoring",
                                                            "private",
                                                            "emergency",
                                                            "authority",
                                                            "army",
                                                            "vip",
                                                            "pedestrian",
                                                            "passenger",
                                                            "hov",
                                                            "taxi",
                                                            "bus",
                                                            "coach",
                                                            "delivery",
                                                            "truck",
                                                            "trailer",
                                                            "motorcycle",
                                                            "moped",
                                                            "bicycle",
                                                            "evehicle",
                                                            "tram",
                                                            "rail_urban",
                                                            "rail",
                                                            "rail_electric",
                                                            "rail_fast",
                                                            "ship",
                                                            "custom1",
                                                            "custom2",
                                                            "all",
                                                            "public_emergency",
                                                            "public_army",
                                                            "public_transport",
                                                            "public_authority",
                                                            "transport",
                                                            "lightrail",
                                                            "cityrail",
                                                            "rail_slow"};

// SUMO 1.15 writes net version 1.9; later releases write their own release number.
constexpr int kOwnMajor = 1, kOwnMinor = 9;

// The attributes that hold a space-separated list of vehicle classes.
constexpr std::array<const char*, 4> kClassLists = {"allow", "disallow", "changeLeft", "changeRight"};

std::string Describe(const pugi::xml_node& n) {
  const std::string tag = n.name();
  if (const char* id = n.attribute("id").value(); *id) return tag + " '" + id + "'";
  if (n.attribute("from") && n.attribute("to"))
    return tag + " '" + n.attribute("from").value() + "' -> '" + n.attribute("to").value() + "'";
  if (n.parent() && n.parent().attribute("id")) return tag + " of " + Describe(n.parent());
  return tag;
}

std::vector<std::string> Split(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& w : v) s += (s.empty() ? "" : " ") + w;
  return s;
}

// Checks (and with `fix`, patches) the class lists of one element.
void ExamineClasses(pugi::xml_node n, bool fix, NetworkCheck& out) {
  for (const char* attr : kClassLists) {
    pugi::xml_attribute a = n.attribute(attr);
    if (!a) continue;
    std::vector<std::string> kept;
    for (const std::string& c : Split(a.value())) {
      if (IsSumo115VehicleClass(c)) {
        kept.push_back(c);
        continue;
      }
      out.problems.push_back({Describe(n), "vehicle class '" + c + "' in " + attr + " is unknown to SUMO 1.15",
                              "drop '" + c + "' from " + attr});
    }
    if (!fix || kept.size() == Split(a.value()).size()) continue;
    if (!kept.empty() || std::string(attr).starts_with("change")) {
      a.set_value(Join(kept).c_str());  // an empty change list: no class may change, as before
    } else if (std::string(attr) == "allow") {
      n.remove_attribute(a);  // it allowed only unknown classes: closed to every class SUMO has
      n.remove_attribute("disallow");
      n.append_attribute("disallow") = "all";
    } else {
      n.remove_attribute(a);
    }
  }
}

int LaneCount(const pugi::xml_node& edge) {
  int lanes = 0;
  for (pugi::xml_node l = edge.child("lane"); l; l = l.next_sibling("lane")) ++lanes;
  return lanes;
}

void ExamineBidi(pugi::xml_node net, bool fix, NetworkCheck& out) {
  std::vector<pugi::xml_node> drop;
  for (pugi::xml_node e = net.child("edge"); e; e = e.next_sibling("edge")) {
    const char* bidi = e.attribute("bidi").value();
    if (!*bidi || LaneCount(e) < 2) continue;
    out.problems.push_back({Describe(e),
                            "is a bidi edge (with '" + std::string(bidi) + "') of " + std::to_string(LaneCount(e)) +
                                " lanes: SUMO 1.15 supports bidi edges of one lane only (it aborts on an assertion)",
                            "drop the bidi attribute of both edges (they run as two one-way edges)"});
    drop.push_back(e);
    if (pugi::xml_node partner = net.find_child_by_attribute("edge", "id", bidi)) drop.push_back(partner);
  }
  if (fix)
    for (pugi::xml_node e : drop) e.remove_attribute("bidi");
}

bool NewerFormat(const std::string& version) {
  int major = 0, minor = 0;
  if (std::sscanf(version.c_str(), "%d.%d", &major, &minor) != 2) return false;
  return major > kOwnMajor || (major == kOwnMajor && minor > kOwnMinor);
}

NetworkCheck Examine(pugi::xml_document& doc, const std::string& net_file, bool fix) {
  pugi::xml_node net = doc.child("net");
  if (!net)
    throw ConfigError(net_file, "net", "no <net> element: not a SUMO network",
                      "give a .net.xml written by netconvert (or sumodrive import-osm)");
  NetworkCheck out;
  out.version = net.attribute("version").value();
  out.newer_format = NewerFormat(out.version);
  std::vector<pugi::xml_node> stack = {net};
  while (!stack.empty()) {
    pugi::xml_node n = stack.back();
    stack.pop_back();
    ExamineClasses(n, fix, out);
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element) stack.push_back(c);
  }
  ExamineBidi(net, fix, out);
  return out;
}

void Load(pugi::xml_document& doc, const std::string& net_file) {
  const pugi::xml_parse_result r = doc.load_file(net_file.c_str());
  if (!r)
    throw ConfigError(net_file, "network", std::string("cannot read it as XML: ") + r.description(),
                      "check that the file exists and is a .net.xml");
}

}  // namespace

bool IsSumo115VehicleClass(std::string_view name) {
  return std::find(kKnownClasses.begin(), kKnownClasses.end(), name) != kKnownClasses.end();
}

NetworkCheck CheckNetwork(const std::string& net_file) {
  pugi::xml_document doc;
  Load(doc, net_file);
  return Examine(doc, net_file, false);
}

std::vector<std::string> FixNetwork(const std::string& net_file, const std::string& out_file) {
  pugi::xml_document doc;
  Load(doc, net_file);
  const NetworkCheck check = Examine(doc, net_file, true);
  std::vector<std::string> changes;
  for (const NetworkProblem& p : check.problems) changes.push_back(p.where + ": " + p.fix);
  const std::string tmp = out_file + ".tmp" + std::to_string(::getpid());
  if (!doc.save_file(tmp.c_str(), "    "))
    throw ConfigError(out_file, "network_fixes", "cannot write the patched network here",
                      "check that the folder exists and is writable");
  std::filesystem::rename(tmp, out_file);
  return changes;
}

}  // namespace sd
