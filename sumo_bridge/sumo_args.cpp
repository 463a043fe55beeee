#include "sumo_bridge/sumo_args.hpp"

#include <cstdio>

#include "core/config_error.hpp"
#include "core/runtime_failure.hpp"

namespace sd {
namespace {

std::string Joined(const std::vector<std::string>& files) {
  std::string s;
  for (const std::string& f : files) s += (s.empty() ? "" : ",") + f;
  return s;
}

}  // namespace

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
  // --time-to-teleport moves stuck background vehicles only: the ego's type turns it off
  // (ego_vehicle_type.hpp), as 120 s is less than the episode's 180 s blocked limit.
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
                                   SumoSeconds(config.begin)};
  if (!config.sumo_warnings) {
    args.push_back("--no-warnings");
    args.push_back("true");
  }
  // The scenario's files first: a programme of ours (a signal study) is loaded last and runs.
  std::string additional = Joined(config.additional_files);
  if (!additional_file.empty()) additional += (additional.empty() ? "" : ",") + additional_file;
  if (!additional.empty()) {
    args.push_back("--additional-files");
    args.push_back(additional);
  }
  if (!config.route_files.empty()) {
    args.push_back("--route-files");
    args.push_back(Joined(config.route_files));
  }
  return args;
}

}  // namespace sd
