// Runs one evaluation episode, a pure function of (config, route, seed): reset the env,
// let the agent drive until the leaderboard's terminations end the route, and score it.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/metrics.hpp"
#include "core/signal_metrics.hpp"
#include "rl/agent.hpp"
#include "rl/autopilot.hpp"
#include "rl/driving_env.hpp"

namespace sd {

struct EpisodeResult {
  std::string route;
  int seed = 0;
  RouteScore score;
  EventList events;
  std::string end;
  double sim_seconds = 0;   // the env's clock at the end: steps x dt
  double sumo_seconds = 0;  // SUMO's clock at the end, since the reset
  long steps = 0;
  double wall_seconds = 0;
  nlohmann::json raw_events;  // events as read back from a summary (resume), else null
  // The traffic-light metrics of the episode (SignalReport as JSON: SignalsToJson); null for
  // crashed episodes and summaries written before they were recorded.
  nlohmann::json signals;
  // A crashed episode (end "crashed", scored 0): the signal that killed the process running
  // it (0 for any other episode) and that process's last stderr lines.
  int crash_signal = 0;
  std::vector<std::string> crash_stderr;
  std::string crash_reason;  // e.g. "the SUMO server died (signal 9, Killed)"; "" = the process died
  // What the episode's process wrote to stderr while it ran (SUMO's warnings and errors), as
  // `batch` captured it from its worker; empty when none (or not captured).
  std::vector<std::string> messages;
};

// `on_tick` (optional) is called after reset and after every step (e.g. to record video).
EpisodeResult RunEpisode(DrivingEnv& env, Agent& agent, const Route& route, int seed,
                         const std::function<void(const DrivingEnv&, const Agent&)>& on_tick = {});
// RunEpisode with a fresh autopilot.
EpisodeResult RunAutopilotEpisode(DrivingEnv& env, const AutopilotConfig& autopilot, const Route& route, int seed,
                                  const std::function<void(const DrivingEnv&, const Autopilot&)>& on_tick = {});

// One episode's signal metrics as JSON (counts, rates and the classifier's confusion counts),
// and back (the rates are left to SumReports / Report).
nlohmann::json SignalsToJson(const SignalReport& r);
SignalReport SignalsFromJson(const nlohmann::json& j);

// A crashed episode: DS 0, RC 0, IS 0 (a crash is no evidence of safe driving), end "crashed".
EpisodeResult CrashedEpisode(const std::string& route, int seed, int signal, std::vector<std::string> last_stderr);

// A crashed episode also carries "crash": {"signal": "SIGSEGV", "signal_number": 11,
// "last_stderr": [...], "reason" when known}; other episodes have no "crash" key. Captured
// stderr lines are "messages": [...] (absent when none).
nlohmann::json EpisodeToJson(const EpisodeResult& r);
EpisodeResult EpisodeFromJson(const nlohmann::json& j);

}  // namespace sd
