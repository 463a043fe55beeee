#include "experiments/collect_command.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/config_error.hpp"
#include "core/weather_presets.hpp"
#include "experiments/agent_factory.hpp"
#include "experiments/data_dir.hpp"
#include "experiments/experiment_config.hpp"
#include "experiments/route_set.hpp"
#include "experiments/stop_signal.hpp"
#include "experiments/yaml_reader.hpp"

namespace sd {
namespace fs = std::filesystem;

std::string DefaultCollectConfig() { return DataPath("experiments/configs/collect.yaml"); }

namespace {

std::string ReadText(const std::string& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// --hours as frames at the config's tick; ConfigError naming --hours when that is under one
// frame or over kMaxHours.
std::int64_t FramesOfHours(double hours, double dt) {
  constexpr double kMaxHours = 1e5;
  if (!(hours <= kMaxHours))
    throw ConfigError("", "--hours", "expected at most 1e5 h of driving, got " + std::to_string(hours));
  const auto frames = static_cast<std::int64_t>(std::llround(hours * 3600.0 / dt));
  if (frames < 1) {
    char need[64];
    std::snprintf(need, sizeof(need), "%.3g", dt / 3600.0);
    throw ConfigError("", "--hours", "less than one frame of driving (one frame is " + std::to_string(dt) + " s)",
                      std::string("give at least ") + need + " h, or --frames N");
  }
  return frames;
}

// The policy that drives instead of the perturbed autopilot (null for `autopilot`). Its
// checkpoint's BEV geometry becomes the env's; it must see the GT planes the dataset stores.
std::shared_ptr<Agent> CollectDriver(const std::string& spec, ExperimentConfig& base) {
  if (spec == "autopilot") return nullptr;
  std::shared_ptr<Agent> agent = MakeAgent(spec, base);
  for (const auto& [key, source] : base.env.observation.sources)
    if (source != SourceKind::Gt)
      throw ConfigError("", "--agent",
                        spec.substr(4) + " was trained with " + ChannelKeyName(key) + ": " + SourceKindName(source) +
                            ", but collect drives with the GT planes the dataset stores",
                        "give a policy trained on the GT observation");
  return agent;
}

}  // namespace

CollectConfig LoadCollectConfig(const std::string& file, std::int64_t* default_frames, const std::string& agent) {
  YamlReader y(file);
  ExperimentConfig base = ReadExperimentConfig(y);
  CollectConfig c;
  c.config_name = base.name;
  c.config_text = ReadText(file);
  c.driver = CollectDriver(agent, base);
  if (c.driver) c.config_text += "\n# collect --agent " + agent + "\n";  // resume only with the same driver
  c.autopilot = base.autopilot;
  std::vector<std::string> towns = {"town01", "town02", "town03"};
  y.Read("collect.towns", towns);
  ReadRange(y, "collect.vehicles", c.vehicles);
  ReadRange(y, "collect.pedestrians", c.pedestrians);
  c.weather_presets = WeatherPresetNames();
  y.Read("collect.weather_presets", c.weather_presets);
  for (const auto& w : c.weather_presets) WeatherPreset(w, file, "collect.weather_presets");
  y.Read("collect.validation_every", c.validation_every);
  if (c.validation_every < 0)
    throw ConfigError(file, "collect.validation_every", "expected >= 0", "10 holds out one episode in ten; 0 none");
  y.Read("collect.max_episode_seconds", c.max_episode_seconds);
  if (!(c.max_episode_seconds > 0))
    throw ConfigError(file, "collect.max_episode_seconds", "expected a positive duration (s)");
  y.Read("collect.jpeg_quality", c.jpeg_quality);
  if (c.jpeg_quality < 1 || c.jpeg_quality > 100)
    throw ConfigError(file, "collect.jpeg_quality", "expected 1..100", "e.g. 90");
  y.Read("collect.bev_deflate", c.writer.bev_deflate);
  if (c.writer.bev_deflate < 0 || c.writer.bev_deflate > 9)
    throw ConfigError(file, "collect.bev_deflate", "expected a deflate level 0..9", "e.g. 4");
  int seed = 0;
  y.Read("collect.seed", seed);
  if (seed < 0) throw ConfigError(file, "collect.seed", "expected a seed >= 0");
  c.seed = static_cast<std::uint64_t>(seed);
  double frames = 0;
  if (y.Read("collect.frames", frames) && !(frames > 0))
    throw ConfigError(file, "collect.frames", "expected a positive number of frames");
  if (default_frames) *default_frames = static_cast<std::int64_t>(frames);
  ReadPerturbation(y, "collect.perturbation", c.perturbation);
  if (base.autopilot.perturbation.enabled)
    throw ConfigError(file, "autopilot.perturbation", "the collector perturbs the actions itself",
                      "remove autopilot.perturbation and use collect.perturbation");
  y.RejectUnused();

  if (towns.empty()) throw ConfigError(file, "collect.towns", "expected at least one town", "e.g. [town01, town02]");
  // The dataset stores the full privileged BEV and every sensor.
  for (auto& [key, source] : base.env.observation.sources) source = SourceKind::Gt;
  base.env.cameras.enabled = true;
  for (const std::string& town : towns) {
    ExperimentConfig tc = base;
    try {
      tc.network = ResolveNetwork(town, y.dir(), file);
    } catch (const ConfigError& e) {
      throw ConfigError(file, "collect.towns", e.problem(), e.hint());
    }
    tc.env.net_file = tc.network;
    CollectTown t;
    t.name = fs::path(tc.network).stem().stem().string();
    t.env = tc.env;
    t.plan_routes = [tc](TrafficSim& sim) { return PlanRoutes(tc, sim); };
    c.towns.push_back(std::move(t));
  }
  return c;
}

int RunCollect(const CollectCommandOptions& opt) {
  const std::string file = opt.config_file.empty() ? DefaultCollectConfig() : opt.config_file;
  if (!fs::exists(file))
    throw ConfigError(file, "--config", "no such config file", "give --config FILE or restore collect.yaml");
  std::int64_t config_frames = 0;
  CollectConfig config = LoadCollectConfig(file, &config_frames, opt.agent);
  if (opt.seed >= 0) config.seed = static_cast<std::uint64_t>(opt.seed);
  CollectOptions co;
  co.out_dir = opt.out_dir;
  co.resume = opt.resume;
  co.quiet = opt.quiet;
  const double dt = config.towns.front().env.dt;
  if (opt.frames > 0 && opt.hours > 0)
    throw ConfigError("", "--frames", "give the size in frames or in hours, not both");
  if (opt.frames > 0)
    co.frames = opt.frames;
  else if (opt.hours > 0)
    co.frames = FramesOfHours(opt.hours, dt);
  else
    co.frames = config_frames;
  if (co.frames <= 0)
    throw ConfigError(file, "collect.frames", "no dataset size given", "pass --frames N or --hours H");
  if (!opt.quiet)
    std::fprintf(stderr, "collect: %s, seed %llu, %lld frames (%.2f h of driving at %.0f Hz) into %s\n", file.c_str(),
                 static_cast<unsigned long long>(config.seed), static_cast<long long>(co.frames),
                 co.frames * dt / 3600.0, 1.0 / dt, co.out_dir.c_str());
  const StopSignal stop;  // SIGINT / SIGTERM abandon the running episode; what is finished stays
  co.stop_requested = [] { return StopSignal::received() != 0; };
  const CollectSummary s = CollectDataset(config, co);
  std::printf(
      "{\"frames\": %lld, \"episodes\": %d, \"frames_this_run\": %lld, \"episodes_this_run\": %d, \"seconds\": %.1f, "
      "\"frames_per_second\": %.1f, \"bytes\": %llu, \"bytes_per_frame\": %.0f, \"complete\": %s}\n",
      static_cast<long long>(s.frames), s.episodes, static_cast<long long>(s.frames_this_run), s.episodes_this_run,
      s.seconds, s.frames_per_second, static_cast<unsigned long long>(s.bytes),
      s.frames > 0 ? static_cast<double>(s.bytes) / s.frames : 0.0, s.complete ? "true" : "false");
  if (const int signal = StopSignal::received()) {
    std::fprintf(
        stderr,
        "collect: stopped by %s with %d episodes finished (the running one abandoned); continue with --resume\n",
        SignalName(signal), s.episodes);
    return StopSignal::ExitStatus(signal);
  }
  return 0;
}

void AddCollectCommand(CLI::App& app, int* exit_status) {
  auto collect = std::make_shared<CollectCommandOptions>();
  auto* co = app.add_subcommand("collect",
                                "driving dataset: the perturbed autopilot over the config's towns (HDF5, resumable)");
  co->add_option("--config", collect->config_file, "collect YAML (default experiments/configs/collect.yaml)")
      ->check(CLI::ExistingFile);
  co->add_option("--out", collect->out_dir, "dataset folder (episode_*.h5, index.json)")->required();
  auto* co_frames =
      co->add_option("--frames", collect->frames, "dataset size in frames (10 Hz)")->check(CLI::PositiveNumber);
  co->add_option("--hours", collect->hours, "dataset size in hours of driving")
      ->check(CLI::PositiveNumber)
      ->excludes(co_frames);
  co->add_option("--seed", collect->seed, "collection seed (default: collect.seed of the config)")
      ->check(CLI::NonNegativeNumber);
  co->add_option("--agent", collect->agent,
                 "who drives: autopilot (perturbed, default) or ppo:CHECKPOINT (the policy, unperturbed, on its "
                 "BEV geometry; the autopilot's action is still recorded as each frame's expert action)");
  co->add_flag("--resume", collect->resume, "continue the dataset in --out after an interruption");
  co->add_flag("--quiet", collect->quiet, "no progress lines");
  co->callback([collect, exit_status] { *exit_status = RunCollect(*collect); });
}

}  // namespace sd
