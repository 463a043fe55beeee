#include "sumo_bridge/signal_programmes.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/config_error.hpp"
#include "core/runtime_failure.hpp"

namespace sd {
namespace {

bool IsYellow(char c) { return c == 'y' || c == 'Y'; }
bool IsRed(char c) { return c == 'r' || c == 'R'; }
bool IsGreen(char c) { return c == 'G' || c == 'g'; }

void CheckConfig(const TrafficConfig& c) {
  const std::string& m = c.signal_mode;
  if (!IsSignalMode(m))
    throw ConfigError("", "traffic.signal_mode", "unknown value '" + m + "'",
                      "use one of: sumo, static, scaled, actuated, delay_based, off");
  const std::string& v = c.signal_convention;
  if (!IsSignalConvention(v))
    throw ConfigError("", "traffic.signal_convention", "unknown value '" + v + "'", "use one of: net, eu, us");
}

// A phase inserted between two of the programme's own (all-red, red+yellow): fixed length.
SignalPhase Transient(std::string state, double duration) {
  SignalPhase p;
  p.duration = duration;
  p.state = std::move(state);
  return p;
}

// After every phase with a yellow, `seconds` with those links red.
std::vector<SignalPhase> WithAllRed(const std::vector<SignalPhase>& in, double seconds) {
  std::vector<SignalPhase> out;
  for (const SignalPhase& p : in) {
    out.push_back(p);
    if (std::none_of(p.state.begin(), p.state.end(), IsYellow)) continue;
    std::string red = p.state;
    std::replace_if(red.begin(), red.end(), IsYellow, 'r');
    out.push_back(Transient(red, seconds));
  }
  return out;
}

// Before every phase that turns a red link green, red+yellow ('u') on those links.
std::vector<SignalPhase> WithRedYellow(const std::vector<SignalPhase>& in) {
  std::vector<SignalPhase> out;
  const std::size_t n = in.size();
  for (std::size_t k = 0; k < n; ++k) {
    out.push_back(in[k]);
    const std::string& now = in[k].state;
    const std::string& next = in[(k + 1) % n].state;
    std::string ru = now;
    bool any = false;
    for (std::size_t i = 0; i < std::min(now.size(), next.size()); ++i)
      if (IsRed(now[i]) && IsGreen(next[i])) ru[i] = 'u', any = true;
    if (any) out.push_back(Transient(ru, kRedYellowSeconds));
  }
  return out;
}

// Link indices of light `tls` that turn right.
std::vector<int> RightTurnLinks(const RoadMap& map, int tls) {
  std::vector<int> links;
  for (const Lane& lane : map.lanes)
    for (const Connection& con : lane.out) {
      if (con.stop_line < 0 || (con.dir != TurnDir::Right && con.dir != TurnDir::PartRight)) continue;
      const StopLine& sl = map.stop_lines[con.stop_line];
      if (sl.tls == tls && sl.link_index >= 0) links.push_back(sl.link_index);
    }
  return links;
}

}  // namespace

bool IsSignalMode(const std::string& m) {
  return m == "sumo" || m == "static" || m == "scaled" || m == "actuated" || m == "delay_based" || m == "off";
}

bool IsSignalConvention(const std::string& v) { return v == "net" || v == "eu" || v == "us"; }

bool RewritesSignals(const TrafficConfig& c) {
  CheckConfig(c);
  if (c.signal_mode == "off") return false;
  return c.signal_mode != "sumo" || c.cycle_scale != 1.0 || c.yellow_scale != 1.0 || c.all_red > 0 ||
         c.signal_convention != "net" || c.red_light_runners > 0;
}

std::string ProgrammeType(const TrafficLight& tl, const TrafficConfig& c) {
  if (c.signal_mode == "sumo") return tl.type.empty() ? "static" : tl.type;
  if (c.signal_mode == "actuated" || c.signal_mode == "delay_based") return c.signal_mode;
  return "static";
}

std::vector<SignalPhase> RewritePhases(const RoadMap& map, int tls, const TrafficConfig& c) {
  const TrafficLight& tl = map.traffic_lights[tls];
  const std::string type = ProgrammeType(tl, c);
  const bool adaptive = type != "static";
  const bool own_bounds = c.signal_mode == "sumo";  // the net's minDur/maxDur, scaled
  std::vector<SignalPhase> phases;
  for (SignalPhase p : tl.phases) {
    const bool yellow = std::any_of(p.state.begin(), p.state.end(), IsYellow);
    const double k = yellow ? c.yellow_scale : c.cycle_scale;
    p.duration *= k;
    if (adaptive && !yellow && own_bounds) p.min_duration *= k, p.max_duration *= k;
    if (adaptive && !yellow && !own_bounds)
      p.min_duration = std::max(5.0, 0.5 * p.duration), p.max_duration = 2.0 * p.duration;
    if (!adaptive || yellow) p.min_duration = p.max_duration = 0;
    phases.push_back(p);
  }
  for (SignalPhase& p : phases) p.duration = std::max(1.0, p.duration);
  if (c.all_red > 0) phases = WithAllRed(phases, c.all_red);
  if (c.signal_convention == "eu") phases = WithRedYellow(phases);
  if (c.signal_convention == "us")
    for (int link : RightTurnLinks(map, tls))
      for (SignalPhase& p : phases)
        if (link < static_cast<int>(p.state.size()) && IsRed(p.state[link])) p.state[link] = 's';
  return phases;
}

std::string WriteSignalProgrammes(const RoadMap& map, const TrafficConfig& config, const std::string& tag,
                                  const std::vector<bool>* only) {
  if (!RewritesSignals(config)) return "";
  const std::string& mode = config.signal_mode;
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("sumodrive_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / ("signals_" + mode + "_" + tag + ".add.xml");
  std::ofstream out(file);
  out << "<additional>\n";
  if (config.red_light_runners > 0)
    out << "  <vType id=\"" << kRedRunnerType << "\" jmDriveAfterRedTime=\"" << config.red_runner_time << "\"/>\n";
  for (std::size_t i = 0; i < map.traffic_lights.size(); ++i) {
    if (only && !(*only)[i]) continue;
    const TrafficLight& tl = map.traffic_lights[i];
    out << "  <tlLogic id=\"" << tl.id << "\" programID=\"sd_" << mode << "\" type=\"" << ProgrammeType(tl, config)
        << "\" offset=\"" << tl.offset << "\">\n";
    for (const SignalPhase& ph : RewritePhases(map, static_cast<int>(i), config)) {
      out << "    <phase duration=\"" << ph.duration << "\" state=\"" << ph.state << "\"";
      if (ph.max_duration > 0) out << " minDur=\"" << ph.min_duration << "\" maxDur=\"" << ph.max_duration << "\"";
      out << "/>\n";
    }
    out << "  </tlLogic>\n";
  }
  out << "</additional>\n";
  if (!out) throw RuntimeFailure(file.string() + ": cannot write the signal programmes (traffic.signal_mode)");
  return file.string();
}

}  // namespace sd
