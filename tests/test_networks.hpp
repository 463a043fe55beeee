// Small SUMO networks made by a test: netconvert from nodes and edges files written here,
// then edited the way real nets differ from what SUMO 1.15 runs (a vehicle class newer than
// 1.15, a multi-lane bidi edge). Used by the network-check and scenario tests.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace sd_test {

inline std::string ReadText(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void WriteText(const std::filesystem::path& file, const std::string& text) { std::ofstream(file) << text; }

// `dir`/`name`.net.xml from the given nodes and edges files' text (netconvert, no turnarounds);
// throws when netconvert fails.
inline std::filesystem::path Netconvert(const std::filesystem::path& dir, const std::string& name,
                                        const std::string& nodes, const std::string& edges) {
  WriteText(dir / (name + ".nod.xml"), nodes);
  WriteText(dir / (name + ".edg.xml"), edges);
  const std::filesystem::path net = dir / (name + ".net.xml");
  const std::string cmd = "netconvert --no-turnarounds true --no-warnings true --xml-validation never -n " +
                          (dir / (name + ".nod.xml")).string() + " -e " + (dir / (name + ".edg.xml")).string() +
                          " -o " + net.string() + " >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("netconvert failed: " + cmd);
  return net;
}

// An L of three two-way streets (150 m each, a-b-c-d; a-b has 2 lanes per direction, the
// others 1), a traffic light at c, no turnarounds: `dir`/`name`.net.xml.
inline std::filesystem::path WriteLNet(const std::filesystem::path& dir, const std::string& name) {
  return Netconvert(
      dir, name,
      "<nodes>\n  <node id=\"a\" x=\"0\" y=\"0\"/>\n  <node id=\"b\" x=\"150\" y=\"0\"/>\n"
      "  <node id=\"c\" x=\"300\" y=\"0\" type=\"traffic_light\"/>\n  <node id=\"d\" x=\"300\" y=\"150\"/>\n"
      "  <node id=\"e\" x=\"450\" y=\"0\"/>\n</nodes>\n",
      "<edges>\n  <edge id=\"ab\" from=\"a\" to=\"b\" numLanes=\"2\" speed=\"13.9\"/>\n"
      "  <edge id=\"ba\" from=\"b\" to=\"a\" numLanes=\"2\" speed=\"13.9\"/>\n"
      "  <edge id=\"bc\" from=\"b\" to=\"c\" speed=\"13.9\"/>\n  <edge id=\"cb\" from=\"c\" to=\"b\" speed=\"13.9\"/>\n"
      "  <edge id=\"cd\" from=\"c\" to=\"d\" speed=\"13.9\"/>\n  <edge id=\"dc\" from=\"d\" to=\"c\" speed=\"13.9\"/>\n"
      "  <edge id=\"ce\" from=\"c\" to=\"e\" speed=\"13.9\"/>\n  <edge id=\"ec\" from=\"e\" to=\"c\" speed=\"13.9\"/>\n"
      "</edges>\n");
}

// Replaces the first `from` in `file` by `to` (throws when absent, so an edit never silently misses).
inline void EditNet(const std::filesystem::path& file, const std::string& from, const std::string& to) {
  std::string text = ReadText(file);
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("'" + from + "' not in " + file.string());
  WriteText(file, text.replace(at, from.size(), to));
}

// Lane bc_0 disallows `scooter`, a class SUMO 1.15 does not know.
inline void AddUnknownClass(const std::filesystem::path& net) {
  EditNet(net, "<lane id=\"bc_0\" ", "<lane id=\"bc_0\" disallow=\"scooter\" ");
}

// Edges ab and ba (2 lanes each) become a bidi pair.
inline void AddMultiLaneBidi(const std::filesystem::path& net) {
  EditNet(net, "<edge id=\"ab\" ", "<edge id=\"ab\" bidi=\"ba\" ");
  EditNet(net, "<edge id=\"ba\" ", "<edge id=\"ba\" bidi=\"ab\" ");
}

// Links of traffic light `tls` in `net` (the length of its first phase's state).
inline std::size_t SignalLinks(const std::filesystem::path& net, const std::string& tls) {
  const std::string text = ReadText(net);
  const auto logic = text.find("<tlLogic id=\"" + tls + "\"");
  const auto state = text.find("state=\"", logic);
  if (logic == std::string::npos || state == std::string::npos) throw std::runtime_error("no tlLogic " + tls);
  return text.find('"', state + 7) - (state + 7);
}

// A SUMO scenario on WriteLNet's net in `dir`: scenario.sumocfg with a flow (dc -> ba, vType
// "bold" with jmDriveAfterRedTime, ids "scn_flow.N"), an additional programme "scn" of light c
// (green on every link for 1000 s: never red) and begin time 100 s.
inline std::filesystem::path WriteScenario(const std::filesystem::path& dir) {
  const std::filesystem::path net = WriteLNet(dir, "scn");
  WriteText(dir / "scn.rou.xml",
            "<routes>\n  <vType id=\"bold\" jmDriveAfterRedTime=\"2\" length=\"4.5\"/>\n"
            "  <flow id=\"scn_flow\" type=\"bold\" begin=\"0\" end=\"10000\" period=\"3\" from=\"dc\" to=\"ba\" "
            "departLane=\"best\" departSpeed=\"max\"/>\n</routes>\n");
  WriteText(dir / "scn.add.xml",
            "<additional>\n  <tlLogic id=\"c\" type=\"static\" programID=\"scn\" offset=\"0\">\n"
            "    <phase duration=\"1000\" state=\"" +
                std::string(SignalLinks(net, "c"), 'G') + "\"/>\n  </tlLogic>\n</additional>\n");
  WriteText(dir / "scenario.sumocfg",
            "<configuration>\n  <input>\n    <net-file value=\"scn.net.xml\"/>\n"
            "    <route-files value=\"scn.rou.xml\"/>\n    <additional-files value=\"scn.add.xml\"/>\n"
            "  </input>\n  <time>\n    <begin value=\"100\"/>\n  </time>\n</configuration>\n");
  return dir / "scenario.sumocfg";
}

}  // namespace sd_test
