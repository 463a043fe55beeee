#include "experiments/episode_runner.hpp"

#include <chrono>

#include "core/channel_key.hpp"
#include "experiments/stop_signal.hpp"

namespace sd {
namespace {

// The first BEV plane of the stop_zone channel when the stop classifier feeds it
// (predicted_binary: every plane all 255 when it says "affected by a red light"), else -1.
int PredictedStopPlane(const ObservationConfig& o) {
  int plane = 0;
  for (ChannelKey key : AllChannelKeys()) {
    if (key == ChannelKey::StopZone) return o.source(key) == SourceKind::PredictedBinary ? plane : -1;
    plane += SourcePlanes(key, o.source(key));
  }
  return -1;
}

SignalMetricsConfig SignalConfig(const EnvConfig& c) {
  SignalMetricsConfig s;
  s.yellow_scale = c.traffic.yellow_scale;
  return s;
}

}  // namespace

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
  SignalMetrics signals(env.map(), SignalConfig(env.config()));
  signals.Reset(route, env.world());
  const int stop_plane = PredictedStopPlane(env.config().observation);
  while (true) {
    const StepResult step = env.Step(autopilot.Act(env));
    ++r.steps;
    signals.Update(env.world(), env.monitor(), step.info.events);
    if (stop_plane >= 0) {
      const Observation& o = env.observation();
      signals.AddClassifierTick(o.bev[static_cast<std::size_t>(stop_plane) * o.height * o.width] == 255,
                                step.info.affected_by_red_light);
    }
    if (on_tick) on_tick(env, autopilot);
    if (step.terminated || step.truncated) break;
  }
  r.signals = SignalsToJson(signals.Report());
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
      if (!e.actor_id.empty()) events.back()["actor_id"] = e.actor_id;  // the other party's own ids
      if (!e.actor_type.empty()) events.back()["actor_type"] = e.actor_type;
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
  if (!r.signals.is_null()) j["signals"] = r.signals;
  if (r.crash_signal != 0)
    j["crash"] = {
        {"signal", SignalName(r.crash_signal)}, {"signal_number", r.crash_signal}, {"last_stderr", r.crash_stderr}};
  if (r.crash_signal != 0 && !r.crash_reason.empty()) j["crash"]["reason"] = r.crash_reason;
  if (!r.messages.empty()) j["messages"] = r.messages;
  return j;
}

nlohmann::json SignalsToJson(const SignalReport& r) {
  nlohmann::json j = {{"distance_m", r.distance_m},
                      {"signals_passed", r.signals_passed},
                      {"red_runs", r.red_runs},
                      {"stops_at_red", r.stops_at_red},
                      {"overshoot_mean_m", r.overshoot_mean_m},
                      {"overshoot_max_m", r.overshoot_max_m},
                      {"stopped_at_red_s", r.stopped_at_red_s},
                      {"dilemma_events", r.dilemma_events},
                      {"dilemma_stopped", r.dilemma_stopped},
                      {"dilemma_cleared", r.dilemma_cleared},
                      {"dilemma_ran_red", r.dilemma_ran_red}};
  if (r.traffic.ran)
    j["traffic"] = {{"vehicles", r.traffic.vehicles},
                    {"duration_s", r.traffic.duration_s},
                    {"waiting_s", r.traffic.waiting_s},
                    {"time_loss_s", r.traffic.time_loss_s},
                    {"junction_passes", r.traffic.junction_passes},
                    {"signalised_junctions", r.traffic.signalised_junctions}};
  if (r.classifier_ran)
    j["classifier"] = {
        {"tp", r.classifier_tp}, {"fp", r.classifier_fp}, {"fn", r.classifier_fn}, {"tn", r.classifier_tn}};
  return j;
}

SignalReport SignalsFromJson(const nlohmann::json& j) {
  SignalReport r;
  r.distance_m = j.at("distance_m").get<double>();
  r.signals_passed = j.at("signals_passed").get<int>();
  r.red_runs = j.at("red_runs").get<int>();
  r.stops_at_red = j.at("stops_at_red").get<int>();
  r.overshoot_mean_m = j.at("overshoot_mean_m").get<double>();
  r.overshoot_max_m = j.at("overshoot_max_m").get<double>();
  r.stopped_at_red_s = j.at("stopped_at_red_s").get<double>();
  r.dilemma_events = j.at("dilemma_events").get<int>();
  r.dilemma_stopped = j.at("dilemma_stopped").get<int>();
  r.dilemma_cleared = j.at("dilemma_cleared").get<int>();
  r.dilemma_ran_red = j.at("dilemma_ran_red").get<int>();
  if (j.contains("traffic")) {
    const nlohmann::json& t = j["traffic"];
    r.traffic.ran = true;
    r.traffic.vehicles = t.at("vehicles").get<long>(), r.traffic.duration_s = t.at("duration_s").get<double>();
    r.traffic.waiting_s = t.at("waiting_s").get<double>(), r.traffic.time_loss_s = t.at("time_loss_s").get<double>();
    r.traffic.junction_passes = t.at("junction_passes").get<long>();
    r.traffic.signalised_junctions = t.at("signalised_junctions").get<int>();
  }
  if (j.contains("classifier")) {
    const nlohmann::json& c = j["classifier"];
    r.classifier_ran = true;
    r.classifier_tp = c.at("tp").get<long>(), r.classifier_fp = c.at("fp").get<long>();
    r.classifier_fn = c.at("fn").get<long>(), r.classifier_tn = c.at("tn").get<long>();
  }
  return r;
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
  if (j.contains("signals")) r.signals = j["signals"];
  if (j.contains("crash")) {
    r.crash_signal = j["crash"].at("signal_number").get<int>();
    r.crash_stderr = j["crash"].at("last_stderr").get<std::vector<std::string>>();
    r.crash_reason = j["crash"].value("reason", std::string());
  }
  if (j.contains("messages")) r.messages = j["messages"].get<std::vector<std::string>>();
  return r;
}

}  // namespace sd
