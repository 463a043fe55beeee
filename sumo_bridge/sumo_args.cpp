#include "sumo_bridge/sumo_args.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/config_error.hpp"
#include "core/runtime_failure.hpp"

namespace sd {

SignalState SumoSignalChar(char c) {
  switch (c) {
    case 'G':
    case 'g':
    case 's':
      return SignalState::Green;
    case 'y':
    case 'Y':
      return SignalState::Yellow;
    case 'r':
    case 'R':
    case 'u':
      return SignalState::Red;
    default:
      return SignalState::None;  // 'o', 'O': off or blinking
  }
}

std::string SumoSeconds(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", seconds);  // SUMO's clock counts milliseconds
  std::string s(buf);
  s.erase(s.find_last_not_of('0') + 1);  // "0.100" -> "0.1", as SUMO's own defaults read
  if (s.back() == '.') s.pop_back();
  return s;
}

std::vector<std::string> SumoArgs(const std::string& net_file, const TrafficConfig& config, std::uint64_t seed,
                                  const std::string& additional_file) {
  std::vector<std::string> args = {"sumo",
                                   "-n",
                                   net_file,
                                   "--step-length",
                                   SumoSeconds(config.dt),
                                   "--seed",
                                   std::to_string(seed % 2147483647),
                                   "--collision.action",
                                   "warn",
                                   "--collision.check-junctions",
                                   "true",
                                   "--collision.mingap-factor",
                                   "0",
                                   "--ignore-junction-blocker",
                                   "-1",
                                   "--pedestrian.striping.jamtime.crossing",
                                   "-1",
                                   "--time-to-teleport",
                                   "120",
                                   "--xml-validation",
                                   "never",
                                   "--no-step-log",
                                   "true",
                                   "--duration-log.disable",
                                   "true",
                                   "--default.action-step-length",
                                   SumoSeconds(config.dt),
                                   "--begin",
                                   "0"};
  if (!config.sumo_warnings) {
    args.push_back("--no-warnings");
    args.push_back("true");
  }
  if (!additional_file.empty()) {
    args.push_back("--additional-files");
    args.push_back(additional_file);
  }
  return args;
}

std::string WriteSignalProgrammes(const RoadMap& map, const TrafficConfig& config, const std::string& tag) {
  const std::string& mode = config.signal_mode;
  if (mode == "sumo" || mode == "off") return "";
  if (mode != "scaled" && mode != "actuated")
    throw ConfigError("", "traffic.signal_mode", "unknown value '" + mode + "'",
                      "use one of: sumo, scaled, actuated, off");
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("sumodrive_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / ("signals_" + mode + "_" + tag + ".add.xml");
  std::ofstream out(file);
  out << "<additional>\n";
  for (const TrafficLight& tl : map.traffic_lights) {
    out << "  <tlLogic id=\"" << tl.id << "\" programID=\"sd_" << mode << "\" type=\""
        << (mode == "actuated" ? "actuated" : "static") << "\" offset=\"" << tl.offset << "\">\n";
    for (const SignalPhase& ph : tl.phases) {
      const bool yellow = ph.state.find_first_of("yY") != std::string::npos;
      double d = ph.duration;
      if (mode == "scaled") d *= yellow ? config.yellow_scale : config.cycle_scale;
      out << "    <phase duration=\"" << std::max(1.0, d) << "\" state=\"" << ph.state << "\"";
      if (mode == "actuated" && !yellow)
        out << " minDur=\"" << std::max(5.0, 0.5 * d) << "\" maxDur=\"" << 2.0 * d << "\"";
      out << "/>\n";
    }
    out << "  </tlLogic>\n";
  }
  out << "</additional>\n";
  if (!out) throw RuntimeFailure(file.string() + ": cannot write the signal programmes (traffic.signal_mode)");
  return file.string();
}

}  // namespace sd
