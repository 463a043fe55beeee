#include "experiments/train_command.hpp"

#include <torch/torch.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>

#include "core/config_error.hpp"
#include "core/metrics.hpp"
#include "experiments/episode_runner.hpp"
#include "experiments/mpi_train.hpp"
#include "experiments/route_set.hpp"
#include "experiments/training_plot.hpp"
#include "rl/env_worker.hpp"
#include "rl/policy_checkpoint.hpp"
#include "rl/ppo_agent.hpp"
#include "rl/ppo_trainer.hpp"

namespace sd {
namespace fs = std::filesystem;

EnvConfig TrainingEnvConfig(const ExperimentConfig& config) {
  EnvConfig env = config.env;
  const MonitorConfig given = config.env.monitors;
  env.monitors = DefaultTrainingMonitors();
  env.monitors.stop_zone_length = given.stop_zone_length;
  env.monitors.light_distance = given.light_distance;
  return env;
}

std::vector<Route> TrainingRoutes(const ExperimentConfig& config, TrafficSim& sim) {
  std::vector<Route> routes = PlanRoutes(config, sim);
  std::set<std::vector<std::string>> test;
  const std::string file = config.routes.file.empty()
                               ? (fs::path(config.network).parent_path() / "routes.yaml").string()
                               : config.routes.file;
  if (fs::exists(file))
    for (const RouteSpec& r : ReadRouteFile(file))
      if (r.split == "test") test.insert(r.edges);
  std::vector<Route> out;
  for (Route& r : routes)
    if (!test.count(r.edges)) out.push_back(std::move(r));
  return out;
}

namespace {

// The live policy as an evaluation agent (deterministic action).
class LivePolicyAgent final : public Agent {
 public:
  explicit LivePolicyAgent(RoachPolicy& p) : policy_(p) {}
  void Reset(std::uint64_t) override {}
  std::array<double, 2> Act(const DrivingEnv& env) override { return PolicyModeAction(policy_, env.observation()); }

 private:
  RoachPolicy& policy_;
};

// A duration in s, > 0 and at most a year (CLI11's own range check would print the bound as a
// 300-digit number).
CLI::Validator PositiveSeconds() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        double s = 0;
        if (!CLI::detail::lexical_cast(v, s) || !(s > 0) || s > 3.2e7)
          return "expected a duration in s, > 0 and at most 3.2e7 (a year); got " + v;
        return "";
      },
      "");
}

std::string SelfExe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's path (/proc/self/exe) to start env workers");
  return p.string();
}

// The nets the workers drive, by file stem (worker i: entry i mod N).
nlohmann::json TownNames(const ExperimentConfig& config) {
  nlohmann::json names = nlohmann::json::array();
  for (const std::string& t :
       config.train_towns.empty() ? std::vector<std::string>{config.network} : config.train_towns)
    names.push_back(fs::path(t).stem().stem().string());
  return names;
}

}  // namespace

int RunTrain(const TrainOptions& opt) {
  const ExperimentConfig config = LoadExperimentConfig(opt.config_file);
  torch::Device device = torch::kCPU;
  if (config.device == "cuda") {
    if (!torch::cuda::is_available())
      throw ConfigError(opt.config_file, "ppo.device", "cuda requested but this LibTorch build has no CUDA device",
                        "use ppo.device: cpu");
    device = torch::kCUDA;
  }
  // The learner's own env: leaderboard scoring for evaluation, and the observation shape.
  ExperimentConfig eval_config = config;
  eval_config.env.monitors = DefaultLeaderboardMonitors();
  eval_config.env.monitors.stop_zone_length = config.env.monitors.stop_zone_length;
  eval_config.env.monitors.light_distance = config.env.monitors.light_distance;
  DrivingEnv eval_env(eval_config.env);
  const std::vector<Route> train_routes = TrainingRoutes(config, eval_env.traffic());
  if (train_routes.empty())
    throw ConfigError(opt.config_file, "routes", "no training routes left after removing the town's test routes",
                      "train on routes: train or random_routes");
  std::vector<Route> eval_routes;
  if (config.ppo.eval_every > 0) {
    eval_config.routes = RouteSource{};
    eval_config.routes.split = config.train_eval.split;
    eval_config.routes.limit = config.train_eval.limit;
    eval_routes = PlanRoutes(eval_config, eval_env.traffic());
  }

  const Observation& obs = eval_env.observation();
  TrainerSetup s;
  s.ppo = config.ppo;
  if (opt.time_budget >= 0) s.ppo.time_budget = opt.time_budget;
  s.shape.channels = obs.channels;
  s.shape.height = obs.height;
  s.shape.width = obs.width;
  s.shape.measurements = static_cast<int>(obs.measurements.size());
  s.device = device;
  s.out_dir = opt.out_dir;
  s.resume = opt.resume;
  s.max_updates = opt.updates;
  s.quiet = opt.quiet;
  s.num_routes = static_cast<int>(train_routes.size());
  s.predictors = MakePredictorServer(TrainingEnvConfig(config));  // the workers' predictors, batched here
  s.worker_argv = {SelfExe(),  "ppo-worker",
                   "--config", fs::absolute(opt.config_file).string(),
                   "--routes", std::to_string(s.num_routes)};
  s.meta = {{"observation", ObservationMeta(config.env)},
            {"config", {{"file", fs::absolute(opt.config_file).string()}, {"name", config.name}}},
            {"training_routes", static_cast<int>(train_routes.size())},
            {"towns", TownNames(config)}};
  if (!eval_routes.empty())
    s.evaluate = [&](RoachPolicy& policy) {
      LivePolicyAgent agent(policy);
      EvalSummary ev;
      for (int seed : config.train_eval.seeds)
        for (const Route& r : eval_routes) {
          const EpisodeResult e = RunEpisode(eval_env, agent, r, seed);
          ev.driving_score += e.score.driving_score;
          ev.route_completion += e.score.route_completion;
          ev.infraction_score += e.score.infraction_score;
          ++ev.episodes;
        }
      if (ev.episodes > 0) {
        ev.driving_score /= ev.episodes;
        ev.route_completion /= ev.episodes;
        ev.infraction_score /= ev.episodes;
      }
      return ev;
    };
  s.after_update = [](const std::string& dir) { PlotTrainingCurves(dir); };
  if (!opt.quiet)
    std::fprintf(stderr, "sumodrive train: %s, towns %s, %d training routes, %d eval routes, %d workers, %s, %s\n",
                 config.name.c_str(), TownNames(config).dump().c_str(), s.num_routes,
                 static_cast<int>(eval_routes.size()), s.ppo.n_envs, s.shape.Describe().c_str(), device.str().c_str());
  std::optional<DdppoRank> ddppo;  // under mpirun -np N > 1 (experiments/mpi_train.hpp)
  if (MpiWorld::Get().distributed()) ddppo.emplace(MpiWorld::Get(), &s);
  const int status = TrainPpo(s);
  if (ddppo) ddppo->Report();
  return status;
}

int RunExportPolicy(const std::string& in, const std::string& out) {
  ExportPolicy(in, out);
  std::fprintf(stderr, "%s -> %s (%.1f MB)\n", in.c_str(), out.c_str(), fs::file_size(out) / 1e6);
  return 0;
}

ExperimentConfig WorkerTownConfig(ExperimentConfig config, int slot) {
  if (config.train_towns.empty()) return config;
  config.network = config.train_towns[static_cast<std::size_t>(slot) % config.train_towns.size()];
  config.env.net_file = config.network;
  return config;
}

std::vector<Route> CycleRoutes(const std::vector<Route>& routes, int count) {
  std::vector<Route> out;
  if (routes.empty()) return out;
  for (int k = 0; k < count; ++k) out.push_back(routes[static_cast<std::size_t>(k) % routes.size()]);
  return out;
}

int RunPpoWorker(const WorkerOptions& opt) {
  const ExperimentConfig config = WorkerTownConfig(LoadExperimentConfig(opt.config_file), opt.slot);
  const EnvConfig env = TrainingEnvConfig(config);
  return RunEnvWorker(
      env,
      [&](TrafficSim& sim) {
        const std::vector<Route> own = TrainingRoutes(config, sim);
        return opt.routes > 0 ? CycleRoutes(own, opt.routes) : own;
      },
      opt.control_fd, opt.shm_fd);
}

void AddTrainCommand(CLI::App& app, int* exit_status) {
  auto train = std::make_shared<TrainOptions>();
  auto* tr = app.add_subcommand("train", "train ROACH's PPO expert (checkpoints, CSV logs, resumable)");
  tr->add_option("--config", train->config_file, "experiment YAML with a ppo: section")
      ->required()
      ->check(CLI::ExistingFile);
  tr->add_option("--out", train->out_dir, "run folder (last.pt, best.pt, train_log.csv, eval_log.csv)")->required();
  tr->add_flag("--resume", train->resume, "continue the run in --out from its last.pt");
  tr->add_option("--updates", train->updates, "stop after this many updates in total (default: ppo.total_steps)")
      ->check(CLI::Range(1L, 1000000000L));
  tr->add_option("--time-budget", train->time_budget,
                 "seconds of training in this invocation (default: ppo.time_budget)")
      ->check(PositiveSeconds());
  tr->add_flag("--quiet", train->quiet, "no progress lines");
  tr->callback([train, exit_status] { *exit_status = RunTrain(*train); });
}

namespace {
// The flags of `export-policy`: the checkpoint read and the file written.
struct ExportPolicyFlags {
  std::string in, out;
};
}  // namespace

void AddExportPolicyCommand(CLI::App& app, int* exit_status) {
  auto flags = std::make_shared<ExportPolicyFlags>();
  auto* ex = app.add_subcommand("export-policy", "copy a PPO checkpoint without its optimiser state (a few MB)");
  ex->add_option("--ckpt", flags->in, "checkpoint (last.pt or best.pt)")->required()->check(CLI::ExistingFile);
  ex->add_option("--out", flags->out, "output .pt")->required();
  ex->callback([flags, exit_status] { *exit_status = RunExportPolicy(flags->in, flags->out); });
}

void AddPpoWorkerCommand(CLI::App& app, int* exit_status) {
  auto worker = std::make_shared<WorkerOptions>();
  auto* wk = app.add_subcommand("ppo-worker", "");  // internal: an env worker of `train` (empty help hides it)
  wk->add_option("--config", worker->config_file)->required();
  wk->add_option("--control-fd", worker->control_fd)->required();
  wk->add_option("--shm-fd", worker->shm_fd)->required();
  wk->add_option("--slot", worker->slot);
  wk->add_option("--routes", worker->routes);
  wk->callback([worker, exit_status] { *exit_status = RunPpoWorker(*worker); });
}

}  // namespace sd
