// Runs one evaluation episode, a pure function of (config, route, seed): reset the env,
// let the agent drive until the leaderboard's terminations end the route, and score it.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "core/metrics.hpp"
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
};

// `on_tick` (optional) is called after reset and after every step (e.g. to record video).
EpisodeResult RunEpisode(DrivingEnv& env, Agent& agent, const Route& route, int seed,
                         const std::function<void(const DrivingEnv&, const Agent&)>& on_tick = {});
// RunEpisode with a fresh autopilot.
EpisodeResult RunAutopilotEpisode(DrivingEnv& env, const AutopilotConfig& autopilot, const Route& route, int seed,
                                  const std::function<void(const DrivingEnv&, const Autopilot&)>& on_tick = {});

nlohmann::json EpisodeToJson(const EpisodeResult& r);
EpisodeResult EpisodeFromJson(const nlohmann::json& j);

}  // namespace sd
