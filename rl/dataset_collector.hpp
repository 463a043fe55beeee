// DatasetCollector: the driving dataset's producer (docs/dataset.md). The autopilot drives
// random routes of the configured towns at the env's 10 Hz, its actions perturbed by
// TriangularPerturbation, with a random traffic density and a random starting weather that
// drifts (weather.dynamic) per episode; every tick becomes one DatasetFrame (three JPEG
// cameras, the 15-plane privileged BEV, measurements, GNSS/IMU/speed, true pose, route
// targets, red-light label, light state, weather, actions) in one HDF5 file per episode,
// plus DIR/index.json. Episode e is a pure function of (config, seed, e): town e mod towns,
// the rest drawn from SplitMix64(seed, e). So --resume after a crash re-collects only the
// unfinished episode, and the dataset is the same bit for bit.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "perception/dataset/episode_writer.hpp"
#include "rl/action_perturbation.hpp"
#include "rl/agent.hpp"
#include "rl/autopilot.hpp"
#include "rl/driving_env.hpp"

namespace sd {

struct CollectTown {
  std::string name;  // e.g. town01
  EnvConfig env;     // its network; the population and weather preset are set per episode
  // The routes to draw from (e.g. the town's train split), planned on the env's simulator.
  std::function<std::vector<Route>(TrafficSim&)> plan_routes;
};

struct CollectConfig {
  std::vector<CollectTown> towns;
  AutopilotConfig autopilot;  // its own perturbation must be off: `perturbation` replaces it
  PerturbationConfig perturbation;
  std::array<int, 2> vehicles = {20, 80};      // [min, max] background vehicles per episode
  std::array<int, 2> pedestrians = {20, 100};  // [min, max] pedestrians per episode
  std::vector<std::string> weather_presets;    // starting weather drawn per episode (drifts after)
  int validation_every = 10;                   // one episode in each block of this many is validation
  double max_episode_seconds = 180;            // s of driving after which an episode ends (max_length)
  int jpeg_quality = 90;
  EpisodeWriterOptions writer;
  // Who drives (optional): e.g. a trained policy, for perception measured on the states it
  // visits. Null: the autopilot with `perturbation`. Either way each frame's expert action is
  // the autopilot's on that state and its applied action what drove.
  std::shared_ptr<Agent> driver;
  std::string config_name, config_text;  // recorded in every file; the text's hash guards --resume
  std::uint64_t seed = 0;
};

struct CollectOptions {
  std::string out_dir;
  std::int64_t frames = 0;  // dataset size to reach (frames over all episodes)
  bool resume = false;
  bool quiet = false;  // no progress lines
  // Test hook, simulating a crash: stop dead (no Finish, no index update) when the running
  // episode reaches this many frames in this run's episode number `abort_episode` (-1 never).
  int abort_episode = -1;
  std::int64_t abort_frame = 0;
  // Asked before every frame (optional): true abandons the running episode the same way (its
  // .tmp left for --resume to clear) and ends the collection, e.g. on SIGINT / SIGTERM.
  std::function<bool()> stop_requested;
};

struct CollectSummary {
  std::int64_t frames = 0;  // in the dataset now
  std::int64_t frames_this_run = 0;
  int episodes = 0, episodes_this_run = 0;
  double seconds = 0;            // wall time of this run
  double frames_per_second = 0;  // this run
  std::uint64_t bytes = 0;       // size of the episode files now
  bool complete = false;         // the target size is reached
  bool aborted = false;          // the test hook fired or a stop was requested
};

// What episode e will be (a pure function of the config, the seed and e).
struct EpisodePlan {
  int episode = 0;
  int town = 0;                  // index into CollectConfig::towns
  std::uint64_t route_draw = 0;  // route = routes[route_draw % routes]
  int vehicles = 0, pedestrians = 0;
  std::string weather;
  std::uint64_t episode_seed = 0;  // < 2^63
  std::string split;
};
EpisodePlan PlanEpisode(const CollectConfig& config, int episode);

// Runs (or resumes) the collection into options.out_dir. ConfigError for bad input (an
// existing dataset without --resume, a resume with another config or seed, ...).
CollectSummary CollectDataset(const CollectConfig& config, const CollectOptions& options);

}  // namespace sd
