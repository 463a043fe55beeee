#include "experiments/episode_runner.hpp"

#include <chrono>

#include "experiments/stop_signal.hpp"

namespace sd {

EpisodeResult RunAutopilotEpisode(DrivingEnv& env, const AutopilotConfig& autopilot_config, const Route& route,
                                  int seed, const std::function<void(const DrivingEnv&, const Autopilot&)>& on_tick) {
  Autopilot autopilot(autopilot_config);
  if (!on_tick) return RunEpisode(env, autopilot, route, seed);
  return RunEpisode(env, autopilot, route, seed, [&](const DrivingEnv& e, const Agent&) { on_tick(e, autopilot); });
}

EpisodeResult RunEpisode(DrivingEnv& env, Agent& autopilot, const Route& route, int seed,
                         const std::function<void(const DrivingEnv&, const Agent&)>& on_tick) {
  const auto t0 = std::chrono::steady_clock::now();
  autopilot.Reset(static_cast<std::uint64_t>(seed));
  env.Reset(static_cast<std::uint64_t>(seed), route);
  if (on_tick) on_tick(env, autopilot);
  EpisodeResult r;
  r.route = route.name;
  r.seed = seed;
  while (true) {
    const StepResult step = env.Step(autopilot.Act(env));
    ++r.steps;
    if (on_tick) on_tick(env, autopilot);
    if (step.terminated || step.truncated) break;
  }
  const EpisodeMonitor& m = env.monitor();
  r.events = m.all_events();
  r.score = ScoreRoute(r.events, m.route_completion(), m.outside_fraction());
  r.end = EpisodeEndName(m.end());
  r.sim_seconds = env.world().time();
  r.sumo_seconds = env.traffic_seconds();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

nlohmann::json EpisodeToJson(const EpisodeResult& r) {
  nlohmann::json events = r.raw_events.is_null() ? nlohmann::json::array() : r.raw_events;
  if (r.raw_events.is_null())
    for (const Event& e : r.events) {
      if (e.type == EventType::RouteCompleted) continue;
      events.push_back({{"type", EventName(e.type)},
                        {"t", e.t},
                        {"x", e.x},
                        {"y", e.y},
                        {"actor", e.actor},
                        {"ego_speed", e.ego_speed},
                        {"on_crossing", e.on_crossing}});
    }
  nlohmann::json j = {{"route", r.route},
                      {"seed", r.seed},
                      {"driving_score", r.score.driving_score},
                      {"route_completion", r.score.route_completion},
                      {"infraction_score", r.score.infraction_score},
                      {"infractions", r.score.infractions},
                      {"events", events},
                      {"end", r.end},
                      {"sim_seconds", r.sim_seconds},
                      {"sumo_seconds", r.sumo_seconds},
                      {"steps", r.steps},
                      {"wall_seconds", r.wall_seconds}};
  if (r.crash_signal != 0)
    j["crash"] = {
        {"signal", SignalName(r.crash_signal)}, {"signal_number", r.crash_signal}, {"last_stderr", r.crash_stderr}};
  return j;
}

EpisodeResult CrashedEpisode(const std::string& route, int seed, int signal, std::vector<std::string> last_stderr) {
  EpisodeResult r;
  r.route = route;
  r.seed = seed;
  r.end = "crashed";
  r.score = ScoreRoute({}, 0.0, 0.0);  // for the infraction keys
  r.score.driving_score = 0;
  r.score.route_completion = 0;
  r.score.infraction_score = 0;
  r.raw_events = nlohmann::json::array();
  r.crash_signal = signal;
  r.crash_stderr = std::move(last_stderr);
  return r;
}

EpisodeResult EpisodeFromJson(const nlohmann::json& j) {
  EpisodeResult r;
  r.route = j.at("route").get<std::string>();
  r.seed = j.at("seed").get<int>();
  r.score.driving_score = j.at("driving_score").get<double>();
  r.score.route_completion = j.at("route_completion").get<double>();
  r.score.infraction_score = j.at("infraction_score").get<double>();
  r.score.infractions = j.at("infractions").get<std::map<std::string, int>>();
  r.end = j.at("end").get<std::string>();
  r.sim_seconds = j.at("sim_seconds").get<double>();
  r.sumo_seconds = j.value("sumo_seconds", r.sim_seconds);  // summaries before it was recorded
  r.steps = j.at("steps").get<long>();
  r.wall_seconds = j.value("wall_seconds", 0.0);
  r.raw_events = j.at("events");
  if (j.contains("crash")) {
    r.crash_signal = j["crash"].at("signal_number").get<int>();
    r.crash_stderr = j["crash"].at("last_stderr").get<std::vector<std::string>>();
  }
  return r;
}

}  // namespace sd
