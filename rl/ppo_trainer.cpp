#include "rl/ppo_trainer.hpp"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/config_error.hpp"
#include "rl/policy_checkpoint.hpp"
#include "rl/ppo_update.hpp"
#include "rl/rollout_buffer.hpp"

namespace sd {
namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

// Set by SIGINT / SIGTERM: the run finishes its update, saves last.pt and stops. The one
// piece of process-wide state here; a signal handler can reach nothing else.
volatile std::sig_atomic_t g_stop_requested = 0;
extern "C" void RequestStop(int) { g_stop_requested = 1; }

double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

struct Counters {
  long update = 0;
  std::int64_t env_steps = 0;
  long episodes = 0, dropped_episodes = 0, worker_restarts = 0;
  int kl_stops = 0;
  double learning_rate = 0;
  double best_ds = -1;
  long best_update = -1;
  double train_seconds = 0;
};

json CountersToJson(const Counters& c) {
  return {{"update", c.update},           {"env_steps", c.env_steps},     {"episodes", c.episodes},
          {"dropped_episodes", c.dropped_episodes}, {"worker_restarts", c.worker_restarts},
          {"kl_stops", c.kl_stops},       {"learning_rate", c.learning_rate}, {"best_ds", c.best_ds},
          {"best_update", c.best_update}, {"train_seconds", c.train_seconds}};
}

Counters CountersFromJson(const json& j) {
  Counters c;
  c.update = j.at("update").get<long>();
  c.env_steps = j.at("env_steps").get<std::int64_t>();
  c.episodes = j.at("episodes").get<long>();
  c.dropped_episodes = j.value("dropped_episodes", 0L);
  c.worker_restarts = j.value("worker_restarts", 0L);
  c.kl_stops = j.at("kl_stops").get<int>();
  c.learning_rate = j.at("learning_rate").get<double>();
  c.best_ds = j.value("best_ds", -1.0);
  c.best_update = j.value("best_update", -1L);
  c.train_seconds = j.value("train_seconds", 0.0);
  return c;
}

// Keeps the header and the rows whose first column (update) is <= `last_update`.
void TruncateCsv(const std::string& path, long last_update) {
  if (!fs::exists(path)) return;
  std::ifstream in(path);
  std::stringstream out;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {
      out << line << "\n";
      header = false;
      continue;
    }
    try {
      if (std::stol(line.substr(0, line.find(','))) <= last_update) out << line << "\n";
    } catch (const std::exception&) {
    }
  }
  in.close();
  const std::string tmp = path + ".tmp";
  std::ofstream(tmp) << out.str();
  fs::rename(tmp, path);
}

void AppendCsv(const std::string& path, const std::string& header, const std::string& row) {
  const bool fresh = !fs::exists(path);
  std::ofstream f(path, std::ios::app);
  if (fresh) f << header << "\n";
  f << row << "\n";
  f.flush();
}

std::string Hms(double s) {
  char b[32];
  const long t = static_cast<long>(s);
  std::snprintf(b, sizeof(b), "%ldh%02ldm%02lds", t / 3600, (t / 60) % 60, t % 60);
  return b;
}

void SetLearningRate(torch::optim::Adam& opt, double lr) {
  for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
}

struct EpisodeStat {
  double ret = 0;
  long length = 0;
  double route_completion = 0;
};

}  // namespace

int TrainPpo(const TrainerSetup& s) {
  const PpoConfig& c = s.ppo;
  if (s.num_routes <= 0) throw ConfigError("", "routes", "no training routes", "give the config routes to train on");
  at::set_num_threads(c.threads);
  fs::create_directories(s.out_dir);
  const std::string last_path = (fs::path(s.out_dir) / "last.pt").string();
  const std::string best_path = (fs::path(s.out_dir) / "best.pt").string();
  const std::string csv_path = (fs::path(s.out_dir) / "train_log.csv").string();
  const std::string eval_path = (fs::path(s.out_dir) / "eval_log.csv").string();
  const std::string episodes_path = (fs::path(s.out_dir) / "episodes.csv").string();

  torch::manual_seed(c.seed);
  PolicyShape shape = s.shape;
  shape.init_concentration = c.init_concentration;
  RoachPolicy policy(shape);
  policy->to(s.device);
  torch::optim::Adam optimizer(policy->parameters(), torch::optim::AdamOptions(c.learning_rate).eps(c.adam_eps));
  std::mt19937_64 rng(c.seed);
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(c.seed ^ 0x9e3779b97f4a7c15ULL);
  Counters n;
  n.learning_rate = c.learning_rate;

  if (fs::exists(last_path)) {
    if (!s.resume)
      throw ConfigError(s.out_dir, "--out", "already holds a training run (last.pt)",
                        "add --resume to continue it, or choose another --out");
    PolicyCheckpoint ck = LoadPolicyCheckpoint(last_path, policy, &optimizer);
    n = CountersFromJson(ck.meta.at("counters"));
    std::istringstream(ck.meta.at("rng").at("learner").get<std::string>()) >> rng;
    if (ck.torch_rng.defined()) gen.set_state(ck.torch_rng);
    if (c.kl_stops_per_halving <= 0) n.learning_rate = c.learning_rate;  // constant schedule: the config's
    SetLearningRate(optimizer, n.learning_rate);
    TruncateCsv(csv_path, n.update);
    TruncateCsv(eval_path, n.update);
    TruncateCsv(episodes_path, n.update);
    if (!s.quiet)
      std::fprintf(stderr, "sumodrive train: resuming %s at update %ld (%lld env steps)\n", s.out_dir.c_str(), n.update,
                   static_cast<long long>(n.env_steps));
  } else {
    fs::remove(csv_path);
    fs::remove(eval_path);
    fs::remove(episodes_path);
  }

  // last.pt carries the optimiser for resuming; best.pt is the policy alone (for evaluation).
  auto save = [&](const std::string& path) {
    PolicyCheckpoint ck;
    ck.meta = s.meta;
    ck.meta["ppo_seed"] = c.seed;
    ck.meta["counters"] = CountersToJson(n);
    std::ostringstream r;
    r << rng;
    ck.meta["rng"] = {{"learner", r.str()}};
    ck.torch_rng = gen.get_state();
    SavePolicyCheckpoint(path, policy, path == best_path ? nullptr : &optimizer, ck);
  };

  g_stop_requested = 0;
  std::signal(SIGINT, RequestStop);
  std::signal(SIGTERM, RequestStop);
  const int N = c.n_envs, T = c.n_steps;
  const ObservationShape oshape{shape.channels, shape.height, shape.width, shape.measurements};
  VecEnv venv(s.worker_argv, N, oshape, c.worker_timeout);
  const bool imitate = c.imitation_coef > 0;
  venv.RequestExpertActions(imitate);
  RolloutBuffer buf(T, N, shape.channels, shape.height, shape.width, shape.measurements, s.device);

  auto new_spec = [&] {
    EpisodeSpec e;
    e.route = std::uniform_int_distribution<int>(0, s.num_routes - 1)(rng);
    e.seed = rng() >> 16;
    e.vehicles = std::uniform_int_distribution<int>(c.vehicles[0], std::max(c.vehicles[0], c.vehicles[1]))(rng);
    e.pedestrians =
        std::uniform_int_distribution<int>(c.pedestrians[0], std::max(c.pedestrians[0], c.pedestrians[1]))(rng);
    if (c.start_offset[1] > 0)
      e.start_offset = std::uniform_real_distribution<double>(c.start_offset[0], c.start_offset[1])(rng);
    return e;
  };
  std::vector<EpisodeStat> running(static_cast<std::size_t>(N));
  std::vector<int> ep_start(static_cast<std::size_t>(N), 0);
  std::deque<EpisodeStat> window;
  std::vector<EpisodeSpec> spec_now(static_cast<std::size_t>(N));
  auto reset_envs = [&](const std::vector<int>& ids) {
    if (ids.empty()) return;
    std::vector<EpisodeSpec> specs;
    for (std::size_t k = 0; k < ids.size(); ++k) specs.push_back(new_spec());
    venv.Reset(ids, specs);
    for (std::size_t k = 0; k < ids.size(); ++k) {
      running[ids[k]] = {};
      spec_now[ids[k]] = specs[k];
    }
  };
  // One row per finished episode (what ended it, where), for plots of the ending mix.
  auto log_episode = [&](int env, const EpisodeStat& e, const char* end) {
    const EpisodeSpec& sp = spec_now[env];
    char row[256];
    std::snprintf(row, sizeof(row), "%ld,%d,%d,%llu,%d,%d,%.1f,%ld,%.3f,%.4f,%s", n.update + 1, env, sp.route,
                  static_cast<unsigned long long>(sp.seed), sp.vehicles, sp.pedestrians, sp.start_offset, e.length,
                  e.ret, e.route_completion, end);
    AppendCsv(episodes_path, "update,env,route,seed,vehicles,pedestrians,start_offset,length,return,route_completion,end",
              row);
  };
  auto obs_to = [&](int t, const std::vector<int>& ids) {
    for (int i : ids) {
      buf.bev[t][i].copy_(torch::from_blob(const_cast<std::uint8_t*>(venv.bev(i)),
                                           {shape.channels, shape.height, shape.width}, torch::kUInt8));
      buf.measurements[t][i].copy_(torch::from_blob(const_cast<float*>(venv.slot(i).obs_measurements),
                                                    {shape.measurements}, torch::kFloat32));
      if (imitate) {
        // The autopilot's action as a point of the Beta's support, kept off its edges (full
        // brake would otherwise pull the policy towards a U-shaped Beta).
        const float* e = venv.slot(i).expert_action;
        for (int d = 0; d < 2; ++d) buf.expert_actions[t][i][d] = std::clamp((e[d] + 1.0f) / 2.0f, 0.02f, 0.98f);
        buf.expert_mask[t][i] = 1.0f;
      }
    }
  };
  std::vector<int> all;
  for (int i = 0; i < N; ++i) all.push_back(i);
  // Scratch observation batch for bootstrap values of truncated episodes and the last step.
  auto current_obs = [&](const std::vector<int>& ids, torch::Tensor* bev, torch::Tensor* meas) {
    *bev = torch::empty({static_cast<long>(ids.size()), shape.channels, shape.height, shape.width}, torch::kUInt8);
    *meas = torch::empty({static_cast<long>(ids.size()), shape.measurements}, torch::kFloat32);
    for (std::size_t k = 0; k < ids.size(); ++k) {
      (*bev)[k].copy_(torch::from_blob(const_cast<std::uint8_t*>(venv.bev(ids[k])),
                                       {shape.channels, shape.height, shape.width}, torch::kUInt8));
      (*meas)[k].copy_(torch::from_blob(const_cast<float*>(venv.slot(ids[k]).obs_measurements), {shape.measurements},
                                        torch::kFloat32));
    }
  };

  const long target_updates =
      s.max_updates >= 0 ? s.max_updates : static_cast<long>((c.total_steps + T * N - 1) / (static_cast<long>(T) * N));
  const auto started = Clock::now();
  const double seconds_before = n.train_seconds;
  bool first = true;
  int status = 0;
  const std::string header =
      "update,env_steps,episodes,episode_return,episode_length,route_completion,policy_loss,value_loss,entropy,"
      "exploration_loss,kl,clip_fraction,explained_variance,epochs,learning_rate,collect_steps_per_s,"
      "learn_samples_per_s,steps_per_s,wall_seconds,worker_restarts,dropped_episodes,imitation_loss,imitation_coef,"
      "params_hash";
  while (n.update < target_updates) {
    if (c.time_budget > 0 && Seconds(started, Clock::now()) > c.time_budget) {
      status = 3;
      break;
    }
    if (g_stop_requested) {
      status = 3;
      if (!s.quiet) std::fprintf(stderr, "sumodrive train: stop requested; saving update %ld\n", n.update);
      break;
    }
    if (first || n.update % c.checkpoint_every == 0) {
      reset_envs(all);
      std::fill(ep_start.begin(), ep_start.end(), 0);
      first = false;
    }
    buf.valid.fill_(1);
    buf.dones.fill_(0);
    buf.explore_mask.fill_(0);
    buf.explore_alpha.fill_(1);
    buf.explore_beta.fill_(1);
    buf.expert_mask.fill_(0);
    long finished_now = 0;
    const auto t_collect = Clock::now();
    for (int t = 0; t < T; ++t) {
      obs_to(t, all);
      std::vector<std::array<float, 2>> actions(static_cast<std::size_t>(N));
      {
        torch::NoGradGuard no_grad;
        const PolicyOutput out = policy->Forward(buf.bev[t], buf.measurements[t]);
        const torch::Tensor x = out.dist.Sample(gen).to(s.device);
        buf.actions[t].copy_(x);
        buf.log_probs[t].copy_(out.dist.LogProb(x).sum(1));
        buf.values[t].copy_(out.value);
        buf.old_alpha[t].copy_(out.dist.alpha);
        buf.old_beta[t].copy_(out.dist.beta);
        const torch::Tensor a = (x * 2 - 1).to(torch::kCPU).contiguous();
        auto A = a.accessor<float, 2>();
        for (int i = 0; i < N; ++i) actions[i] = {A[i][0], A[i][1]};
      }
      const std::vector<bool> died = venv.Step(actions);
      std::vector<int> to_reset, truncated;
      auto R = buf.rewards[t];
      for (int i = 0; i < N; ++i) {
        if (died[i]) {
          buf.valid.slice(0, ep_start[i], t + 1).select(1, i).fill_(0);
          buf.dones[t][i] = 1;
          ++n.dropped_episodes;
          log_episode(i, running[i], "dropped_worker_died");
          to_reset.push_back(i);
          continue;
        }
        const WorkerSlot& sl = venv.slot(i);
        R[i] = sl.reward;
        running[i].ret += sl.reward;
        running[i].length += 1;
        running[i].route_completion = sl.route_completion;
        if (sl.terminated || sl.truncated) {
          buf.dones[t][i] = 1;
          const auto end = static_cast<EpisodeEnd>(sl.end);
          if (sl.terminated) buf.MarkExploration(i, t, ep_start[i], end, c.exploration_horizon);
          if (sl.truncated) truncated.push_back(i);
          log_episode(i, running[i], EpisodeEndName(end));
          window.push_back(running[i]);
          if (window.size() > 100) window.pop_front();
          ++n.episodes;
          ++finished_now;
          to_reset.push_back(i);
        }
      }
      if (!truncated.empty()) {  // a time limit is not a terminal state: bootstrap V(s_T)
        torch::NoGradGuard no_grad;
        torch::Tensor bev, meas;
        current_obs(truncated, &bev, &meas);
        const torch::Tensor v = policy->Value(bev.to(s.device), meas.to(s.device)).to(torch::kCPU);
        for (std::size_t k = 0; k < truncated.size(); ++k)
          R[truncated[k]] += static_cast<float>(c.gamma * v[static_cast<long>(k)].item<double>());
      }
      reset_envs(to_reset);
      for (int i : to_reset) ep_start[i] = t + 1;
    }
    torch::Tensor last_values;
    {
      torch::NoGradGuard no_grad;
      torch::Tensor bev, meas;
      current_obs(all, &bev, &meas);
      last_values = policy->Value(bev.to(s.device), meas.to(s.device));
    }
    std::fill(ep_start.begin(), ep_start.end(), 0);
    const double collect_s = Seconds(t_collect, Clock::now());
    buf.ComputeGae(last_values, c.gamma, c.gae_lambda);
    const auto t_learn = Clock::now();
    const double imitation_coef = ImitationCoef(c, n.env_steps);
    const PpoUpdateStats st = PpoUpdate(policy, optimizer, buf, c, gen, imitation_coef);
    const double learn_s = Seconds(t_learn, Clock::now());
    if (st.kl_stop) {
      ++n.kl_stops;
      if (c.kl_stops_per_halving > 0 && n.kl_stops % c.kl_stops_per_halving == 0) {
        n.learning_rate *= 0.5;
        SetLearningRate(optimizer, n.learning_rate);
      }
    }
    ++n.update;
    n.env_steps += static_cast<std::int64_t>(T) * N;
    n.worker_restarts = venv.restarts();
    n.train_seconds = seconds_before + Seconds(started, Clock::now());

    EpisodeStat mean;
    for (const auto& e : window) {
      mean.ret += e.ret / window.size();
      mean.length += e.length;
      mean.route_completion += e.route_completion / window.size();
    }
    const double mean_len = window.empty() ? 0 : static_cast<double>(mean.length) / window.size();
    char row[1024];
    const std::string hash = ParameterHash(*policy);
    std::snprintf(row, sizeof(row),
                  "%ld,%lld,%ld,%.4f,%.1f,%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.4f,%.4f,%d,%.3g,%.1f,%.1f,%.1f,%.1f,%ld,%ld,%.6f,%.4g,%s",
                  n.update, static_cast<long long>(n.env_steps), n.episodes, mean.ret, mean_len,
                  mean.route_completion, st.policy_loss, st.value_loss, st.entropy, st.exploration_loss, st.kl,
                  st.clip_fraction, st.explained_variance, st.epochs, n.learning_rate, T * N / collect_s,
                  st.samples / std::max(learn_s, 1e-9), T * N / (collect_s + learn_s), n.train_seconds,
                  n.worker_restarts, n.dropped_episodes, st.imitation_loss, imitation_coef, hash.c_str());
    AppendCsv(csv_path, header, row);

    std::string eval_note;
    if (s.evaluate && c.eval_every > 0 && n.update % c.eval_every == 0) {
      const EvalSummary ev = s.evaluate(policy);
      char erow[256];
      std::snprintf(erow, sizeof(erow), "%ld,%lld,%.4f,%.4f,%.4f,%d", n.update, static_cast<long long>(n.env_steps),
                    ev.driving_score, ev.route_completion, ev.infraction_score, ev.episodes);
      AppendCsv(eval_path, "update,env_steps,driving_score,route_completion,infraction_score,episodes", erow);
      char note[96];
      std::snprintf(note, sizeof(note), " eval DS %.3f RC %.3f", ev.driving_score, ev.route_completion);
      eval_note = note;
      if (ev.driving_score > n.best_ds) {
        n.best_ds = ev.driving_score;
        n.best_update = n.update;
        save(best_path);
      }
    }
    if (n.update % c.checkpoint_every == 0 || n.update >= target_updates) save(last_path);
    if (s.after_update) s.after_update(s.out_dir);
    if (!s.quiet) {
      const double rate = n.env_steps > 0 ? (T * N) / (collect_s + learn_s) : 0;
      const double eta = rate > 0 ? (target_updates - n.update) * (T * N) / rate : 0;
      std::fprintf(stderr,
                   "update %ld/%ld  steps %lld  %.0f steps/s (collect %.0f, learn %.0f samples/s)  ETA %s  "
                   "return %.1f len %.0f RC %.2f  kl %.4f ent %.3f lr %.2g%s\n",
                   n.update, target_updates, static_cast<long long>(n.env_steps), rate, T * N / collect_s,
                   st.samples / std::max(learn_s, 1e-9), Hms(eta).c_str(), mean.ret, mean_len, mean.route_completion,
                   st.kl, st.entropy, n.learning_rate, eval_note.c_str());
    }
  }
  n.train_seconds = seconds_before + Seconds(started, Clock::now());
  save(last_path);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!s.quiet && status == 3)
    std::fprintf(stderr, "sumodrive train: stopped at update %ld (time budget or signal); run again with --resume\n",
                 n.update);
  if (!fs::exists(best_path)) save(best_path);  // no evaluation ran yet: the latest policy
  return status;
}

}  // namespace sd
