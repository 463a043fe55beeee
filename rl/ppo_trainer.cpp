#include "rl/ppo_trainer.hpp"

#include <ATen/CPUGeneratorImpl.h>
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "core/config_error.hpp"
#include "rl/behaviour_cloning.hpp"
#include "rl/policy_checkpoint.hpp"
#include "rl/ppo_update.hpp"
#include "rl/rollout_buffer.hpp"

namespace sd {
namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

// Set by SIGINT / SIGTERM to the signal's number: the run finishes its update, saves last.pt
// and stops. The one piece of process-wide state here; a signal handler can reach nothing else.
volatile std::sig_atomic_t g_stop_requested = 0;
extern "C" void RequestStop(int signal) { g_stop_requested = signal; }

double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// CPU time (user + system) of this process, all its threads, s.
double LearnerCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(u.ru_utime) + s(u.ru_stime);
}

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
  return {{"update", c.update},
          {"env_steps", c.env_steps},
          {"episodes", c.episodes},
          {"dropped_episodes", c.dropped_episodes},
          {"worker_restarts", c.worker_restarts},
          {"kl_stops", c.kl_stops},
          {"learning_rate", c.learning_rate},
          {"best_ds", c.best_ds},
          {"best_update", c.best_update},
          {"train_seconds", c.train_seconds}};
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

// episodes.csv's columns; `driver`: who chose the executed actions (policy or autopilot).
constexpr const char* kEpisodesHeader =
    "update,env,route,seed,vehicles,pedestrians,start_offset,length,return,route_completion,end,driver";

// A run's episodes.csv from before the `driver` column: the column added, every row
// `policy` (no env was expert-driven then), so that resumed rows line up with the header.
void AddDriverColumn(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line) || line.ends_with(",driver")) return;
  std::stringstream out;
  out << kEpisodesHeader << "\n";
  while (std::getline(in, line))
    if (!line.empty()) out << line << ",policy\n";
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

// The trainer's policy shape: the setup's, with the PPO config's initial Beta concentration.
PolicyShape TrainingShape(const TrainerSetup& s) {
  PolicyShape shape = s.shape;
  shape.init_concentration = s.ppo.init_concentration;
  return shape;
}

// Updates to run in total: --updates, or enough rollouts of T x N steps for total_steps.
long TargetUpdates(const TrainerSetup& s) {
  const int N = s.ppo.n_envs * (s.sync ? s.sync->ranks() : 1), T = s.ppo.n_steps;
  return s.max_updates >= 0 ? s.max_updates
                            : static_cast<long>((s.ppo.total_steps + T * N - 1) / (static_cast<long>(T) * N));
}

// One training run: the state TrainPpo used to keep in locals and lambdas, with its steps as
// named methods. Construction seeds torch and builds the policy and its optimiser; Run()
// resumes or starts, starts the workers and loops collect / update / log / evaluate /
// checkpoint until the update target, the time budget or a stop signal.
class PpoRun {
 public:
  explicit PpoRun(const TrainerSetup& setup);
  // The whole run; returns TrainPpo's status (0 target reached or time budget spent, 128 +
  // the signal when SIGINT / SIGTERM stopped it).
  int Run();

 private:
  // What one PPO update produced, for its log row and progress line.
  struct UpdateOutcome {
    PpoUpdateStats stats;
    double imitation_coef = 0;
    double learn_s = 0;      // s spent in PpoUpdate
    double learn_cpu_s = 0;  // the learner's CPU time in it, core-s
  };
  // Where a rollout's collection time went, s (the rest is booking and copies).
  struct CollectTimes {
    double total_s = 0;
    double env_s = 0;     // waiting for the workers' steps and resets (env, autopilot label, IPC)
    double policy_s = 0;  // the learner's batched forward passes, action draws, bootstrap values
    double learner_cpu_s = 0, worker_cpu_s = 0;  // CPU time of the learner, of all workers, core-s
  };
  // Means over the window of the last (up to 100) finished episodes.
  struct WindowMeans {
    EpisodeStat mean;   // ret and route_completion are means; length is the sum
    double length = 0;  // mean length, steps
  };

  std::string OutPath(const char* name) const { return (fs::path(s_.out_dir) / name).string(); }
  RoachPolicy SeededPolicy() const;

  // Start or resume.
  void ResumeOrStart();
  void Resume();
  void StartWorkers();
  void Save(const std::string& path);

  // The loop's steps.
  bool StopRequested();
  void RestartEpisodesIfDue();
  CollectTimes Collect();
  UpdateOutcome Update();
  WindowMeans MeanOfWindow() const;
  void AppendTrainRow(const UpdateOutcome& u, const CollectTimes& ct, const WindowMeans& w);
  std::string EvaluateIfDue();
  void SaveIfDue();
  void PrintProgress(const UpdateOutcome& u, double collect_s, const WindowMeans& w,
                     const std::string& eval_note) const;
  int Finish();

  // Collection.
  EpisodeSpec NewSpec();
  void ResetEnvs(const std::vector<int>& ids);
  void LogEpisode(int env, const EpisodeStat& e, const char* end);
  void ClearRolloutMarks();
  void CollectStep(int t);
  void CollectHalfStep(int t, int h);
  void EndStep(int t, const std::vector<int>& ids, const std::vector<bool>& died);
  std::vector<std::array<float, 2>> SampleActions(int t, const std::vector<int>& ids);
  void DriveExpertEnvs(const std::vector<int>& ids, std::vector<std::array<float, 2>>* actions);
  const char* Driver(int env) const { return env < ExpertEnvs() ? "autopilot" : "policy"; }
  // The behaviour-cloning phase (PpoConfig::pretrain_updates): the update being collected or
  // run is one of its rollouts; in it every env is expert-driven.
  bool Pretraining() const { return n_.update < c_.pretrain_updates; }
  int ExpertEnvs() const { return Pretraining() ? n_envs_ : c_.expert_envs; }
  PpoUpdateStats Pretrain();
  void DropEpisode(int t, int i);
  bool BookStep(int t, int i, torch::Tensor rewards, std::vector<int>* truncated);
  void BootstrapTruncated(const std::vector<int>& truncated, torch::Tensor rewards);
  torch::Tensor LastValues();
  void StoreObservations(int t, const std::vector<int>& ids);
  void CurrentObservations(const std::vector<int>& ids, torch::Tensor* bev, torch::Tensor* meas) const;

  const TrainerSetup& s_;
  const PpoConfig& c_;
  const std::string last_path_, best_path_, csv_path_, eval_path_, episodes_path_;
  const PolicyShape shape_;
  const int n_envs_, n_steps_;  // N, T
  const bool imitate_;
  const bool labels_;  // the workers send the autopilot's labels (imitation or pretraining)
  const long target_updates_;
  RoachPolicy policy_;
  torch::optim::Adam optimizer_;
  std::mt19937_64 rng_;
  at::Generator gen_;
  Counters n_;
  std::optional<VecEnv> venv_;
  std::optional<RolloutBuffer> buf_;
  std::optional<ImitationBuffer> cloning_;  // the pretraining rollouts' labelled transitions
  std::vector<EpisodeStat> running_;        // per env: return, length, RC of the episode in progress
  std::vector<int> ep_start_;               // per env: rollout step its episode started at
  std::deque<EpisodeStat> window_;          // the last (up to 100) finished episodes
  std::vector<EpisodeSpec> spec_now_;       // per env: route, seed, traffic of the episode in progress
  std::vector<int> all_;                    // 0 .. N-1
  std::vector<int> halves_[2];              // 0 .. N/2-1 and N/2 .. N-1 (ppo.async_halves)
  const bool async_;                        // ppo.async_halves with at least two envs
  Clock::time_point started_;
  double seconds_before_ = 0;  // train_seconds of the runs before a resume
  bool first_ = true;
  int status_ = 0;
  bool stopped_early_ = false;  // by the time budget or a signal
  CollectTimes collect_;        // of the rollout being collected
};

PpoRun::PpoRun(const TrainerSetup& setup)
    : s_(setup),
      c_(setup.ppo),
      last_path_(OutPath("last.pt")),
      best_path_(OutPath("best.pt")),
      csv_path_(OutPath("train_log.csv")),
      eval_path_(OutPath("eval_log.csv")),
      episodes_path_(OutPath("episodes.csv")),
      shape_(TrainingShape(setup)),
      n_envs_(c_.n_envs),
      n_steps_(c_.n_steps),
      imitate_(c_.imitation_coef > 0),
      labels_(imitate_ || c_.pretrain_updates > 0),
      target_updates_(TargetUpdates(setup)),
      policy_(SeededPolicy()),
      optimizer_(policy_->parameters(), torch::optim::AdamOptions(c_.learning_rate).eps(c_.adam_eps)),
      rng_(RankSeed(c_.seed, setup.sync ? setup.sync->rank() : 0)),
      gen_(at::make_generator<at::CPUGeneratorImpl>(RankSeed(c_.seed, setup.sync ? setup.sync->rank() : 0) ^
                                                    0x9e3779b97f4a7c15ULL)),
      running_(static_cast<std::size_t>(n_envs_)),
      ep_start_(static_cast<std::size_t>(n_envs_), 0),
      spec_now_(static_cast<std::size_t>(n_envs_)),
      async_(c_.async_halves && n_envs_ >= 2) {
  n_.learning_rate = c_.learning_rate;
  for (int i = 0; i < n_envs_; ++i) {
    all_.push_back(i);
    halves_[i < n_envs_ / 2 ? 0 : 1].push_back(i);
  }
}

// The policy's initial parameters come from torch's global generator, seeded here.
RoachPolicy PpoRun::SeededPolicy() const {
  torch::manual_seed(c_.seed);
  RoachPolicy policy(shape_);
  policy->to(s_.device);
  return policy;
}

int PpoRun::Run() {
  ResumeOrStart();
  StartWorkers();
  started_ = Clock::now();
  seconds_before_ = n_.train_seconds;
  while (n_.update < target_updates_ &&
         !(s_.sync ? s_.sync->MinOverRanks(StopRequested() ? 0 : 1) == 0 : StopRequested())) {
    RestartEpisodesIfDue();
    const CollectTimes ct = Collect();
    const double collect_s = ct.total_s;
    const UpdateOutcome u = Update();
    const WindowMeans w = MeanOfWindow();
    AppendTrainRow(u, ct, w);
    const std::string eval_note = EvaluateIfDue();
    SaveIfDue();
    if (s_.after_update) s_.after_update(s_.out_dir);
    if (!s_.quiet) PrintProgress(u, collect_s, w, eval_note);
  }
  return Finish();
}

// ---- start or resume ----

void PpoRun::ResumeOrStart() {
  if (fs::exists(last_path_)) {
    if (!s_.resume)
      throw ConfigError(s_.out_dir, "--out", "already holds a training run (last.pt)",
                        "add --resume to continue it, or choose another --out");
    Resume();
  } else {
    fs::remove(csv_path_);
    fs::remove(eval_path_);
    fs::remove(episodes_path_);
  }
}

// Loads last.pt (parameters, optimiser, counters, both generators) and cuts the logs back to
// its update.
void PpoRun::Resume() {
  PolicyCheckpoint ck = LoadPolicyCheckpoint(last_path_, policy_, &optimizer_);
  n_ = CountersFromJson(ck.meta.at("counters"));
  std::istringstream(ck.meta.at("rng").at("learner").get<std::string>()) >> rng_;
  if (ck.torch_rng.defined()) gen_.set_state(ck.torch_rng);
  if (s_.sync && s_.sync->rank() > 0) {  // this rank's own streams, from the checkpoint's
    rng_.seed(RankSeed(rng_(), s_.sync->rank()));
    gen_.set_current_seed(RankSeed(rng_(), s_.sync->rank()));
  }
  if (c_.kl_stops_per_halving <= 0) n_.learning_rate = c_.learning_rate;  // constant schedule: the config's
  SetLearningRate(optimizer_, n_.learning_rate);
  TruncateCsv(csv_path_, n_.update);
  TruncateCsv(eval_path_, n_.update);
  TruncateCsv(episodes_path_, n_.update);
  AddDriverColumn(episodes_path_);
  if (!s_.quiet)
    std::fprintf(stderr, "sumodrive train: resuming %s at update %ld (%lld env steps)\n", s_.out_dir.c_str(), n_.update,
                 static_cast<long long>(n_.env_steps));
}

// Installs the stop handlers, spawns the workers and allocates the rollout buffer.
void PpoRun::StartWorkers() {
  g_stop_requested = 0;
  std::signal(SIGINT, RequestStop);
  std::signal(SIGTERM, RequestStop);
  const ObservationShape oshape{shape_.channels, shape_.height, shape_.width, shape_.measurements};
  venv_.emplace(s_.worker_argv, n_envs_, oshape, c_.worker_timeout, s_.predictors);
  venv_->RequestExpertActions(labels_);
  buf_.emplace(n_steps_, n_envs_, shape_.channels, shape_.height, shape_.width, shape_.measurements, s_.device);
}

// last.pt carries the optimiser for resuming; best.pt is the policy alone (for evaluation).
void PpoRun::Save(const std::string& path) {
  PolicyCheckpoint ck;
  ck.meta = s_.meta;
  ck.meta["ppo_seed"] = c_.seed;
  ck.meta["counters"] = CountersToJson(n_);
  std::ostringstream r;
  r << rng_;
  ck.meta["rng"] = {{"learner", r.str()}};
  ck.torch_rng = gen_.get_state();
  SavePolicyCheckpoint(path, policy_, path == best_path_ ? nullptr : &optimizer_, ck);
}

// ---- the loop's steps ----

// The time budget (status 0) or a signal (128 + its number) ends the run before the next update.
bool PpoRun::StopRequested() {
  if (c_.time_budget > 0 && Seconds(started_, Clock::now()) > c_.time_budget) {
    stopped_early_ = true;
    return true;
  }
  if (g_stop_requested) {
    stopped_early_ = true;
    status_ = 128 + g_stop_requested;
    if (!s_.quiet) std::fprintf(stderr, "sumodrive train: stop requested; saving update %ld\n", n_.update);
    return true;
  }
  return false;
}

// Every env starts a new episode at a (re)start and on checkpoint boundaries, so that a
// resumed run continues exactly like an uninterrupted one.
void PpoRun::RestartEpisodesIfDue() {
  if (first_ || n_.update % c_.checkpoint_every == 0 || (c_.pretrain_updates > 0 && n_.update == c_.pretrain_updates)) {
    ResetEnvs(all_);
    std::fill(ep_start_.begin(), ep_start_.end(), 0);
    first_ = false;
  }
}

// Fills the rollout buffer from the workers and computes its advantages; returns where the
// collection's wall time went.
PpoRun::CollectTimes PpoRun::Collect() {
  ClearRolloutMarks();
  collect_ = {};
  const auto t_collect = Clock::now();
  const double learner_cpu = LearnerCpuSeconds(), worker_cpu = venv_->WorkerCpuSeconds();
  at::set_num_threads(c_.collect_threads > 0 ? c_.collect_threads : c_.threads);
  if (async_) {
    for (int t = 0; t <= n_steps_; ++t)
      for (int h = 0; h < 2; ++h) CollectHalfStep(t, h);
  } else {
    for (int t = 0; t < n_steps_; ++t) CollectStep(t);
  }
  const auto t_last = Clock::now();
  const torch::Tensor last_values = LastValues();
  collect_.policy_s += Seconds(t_last, Clock::now());
  std::fill(ep_start_.begin(), ep_start_.end(), 0);
  collect_.total_s = Seconds(t_collect, Clock::now());
  at::set_num_threads(c_.threads);
  collect_.learner_cpu_s = LearnerCpuSeconds() - learner_cpu;
  collect_.worker_cpu_s = std::max(0.0, venv_->WorkerCpuSeconds() - worker_cpu);
  buf_->ComputeGae(last_values, c_.gamma, c_.gae_lambda);
  return collect_;
}

// One PPO update, the KL-stop learning-rate schedule, and the counters.
PpoRun::UpdateOutcome PpoRun::Update() {
  UpdateOutcome u;
  const auto t_learn = Clock::now();
  const double cpu = LearnerCpuSeconds();
  u.imitation_coef = ImitationCoef(c_, n_.env_steps);
  u.stats = Pretraining() ? Pretrain() : PpoUpdate(policy_, optimizer_, *buf_, c_, gen_, u.imitation_coef, s_.sync);
  u.learn_s = Seconds(t_learn, Clock::now());
  u.learn_cpu_s = LearnerCpuSeconds() - cpu;
  if (u.stats.kl_stop) {
    ++n_.kl_stops;
    if (c_.kl_stops_per_halving > 0 && n_.kl_stops % c_.kl_stops_per_halving == 0) {
      n_.learning_rate *= 0.5;
      SetLearningRate(optimizer_, n_.learning_rate);
    }
  }
  ++n_.update;
  n_.env_steps += static_cast<std::int64_t>(n_steps_) * n_envs_ * (s_.sync ? s_.sync->ranks() : 1);
  n_.worker_restarts = venv_->restarts();
  n_.train_seconds = seconds_before_ + Seconds(started_, Clock::now());
  return u;
}

// A pretraining rollout: its labelled transitions join the phase's buffer; after the last one,
// behaviour cloning on all of them (progress on stderr, a row per 100 steps in cloning_log.csv),
// and the buffer is freed. The stats carry the last 50 steps' mean loss and the samples seen.
PpoUpdateStats PpoRun::Pretrain() {
  if (!cloning_)
    cloning_.emplace(static_cast<long>(c_.pretrain_updates) * n_steps_ * n_envs_, shape_.channels, shape_.height,
                     shape_.width, shape_.measurements);
  cloning_->Append(*buf_);
  PpoUpdateStats st;
  if (n_.update + 1 < c_.pretrain_updates) return st;
  const std::string log = OutPath("cloning_log.csv");
  fs::remove(log);
  const auto t0 = Clock::now();
  double window = 0;
  auto progress = [&](int step, double loss) {
    window += loss;
    if (step % 100 != 0 && step != c_.pretrain_steps) return;
    const double s = Seconds(t0, Clock::now()), n = step % 100 == 0 ? 100 : step % 100;
    AppendCsv(log, "step,loss,seconds",
              std::to_string(step) + "," + std::to_string(window / n) + "," + std::to_string(s));
    window = 0;
    if (!s_.quiet)
      std::fprintf(stderr, "behaviour cloning %d/%d on %ld transitions  loss %.3f  %.0f samples/s  ETA %s\n", step,
                   c_.pretrain_steps, cloning_->size(), loss, step * c_.batch_size / std::max(s, 1e-9),
                   Hms(s / step * (c_.pretrain_steps - step)).c_str());
  };
  const CloningStats cs = CloneBehaviour(policy_, optimizer_, *cloning_, c_.pretrain_steps, c_.batch_size,
                                         c_.max_grad_norm, gen_, progress);
  cloning_.reset();
  st.imitation_loss = cs.last_loss;
  st.samples = cs.samples;
  return st;
}

PpoRun::WindowMeans PpoRun::MeanOfWindow() const {
  WindowMeans w;
  for (const auto& e : window_) {
    w.mean.ret += e.ret / window_.size();
    w.mean.length += e.length;
    w.mean.route_completion += e.route_completion / window_.size();
  }
  w.length = window_.empty() ? 0 : static_cast<double>(w.mean.length) / window_.size();
  return w;
}

// One row of train_log.csv.
void PpoRun::AppendTrainRow(const UpdateOutcome& u, const CollectTimes& ct, const WindowMeans& w) {
  const int T = n_steps_, N = n_envs_;
  const double collect_s = ct.total_s;
  const PpoUpdateStats& st = u.stats;
  const std::string header =
      "update,env_steps,episodes,episode_return,episode_length,route_completion,policy_loss,value_loss,entropy,"
      "exploration_loss,kl,clip_fraction,explained_variance,epochs,learning_rate,collect_steps_per_s,"
      "learn_samples_per_s,steps_per_s,wall_seconds,worker_restarts,dropped_episodes,imitation_loss,imitation_coef,"
      "params_hash,collect_seconds,collect_env_seconds,collect_policy_seconds,learn_seconds,collect_learner_cpu_"
      "seconds,collect_worker_cpu_seconds,learn_cpu_seconds";
  char row[1024];
  const std::string hash = ParameterHash(*policy_);
  std::snprintf(row, sizeof(row),
                "%ld,%lld,%ld,%.4f,%.1f,%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.4f,%.4f,%d,%.3g,%.1f,%.1f,%.1f,%.1f,%ld,%ld,%."
                "6f,%.4g,%s,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f",
                n_.update, static_cast<long long>(n_.env_steps), n_.episodes, w.mean.ret, w.length,
                w.mean.route_completion, st.policy_loss, st.value_loss, st.entropy, st.exploration_loss, st.kl,
                st.clip_fraction, st.explained_variance, st.epochs, n_.learning_rate, T * N / collect_s,
                st.samples / std::max(u.learn_s, 1e-9), T * N / (collect_s + u.learn_s), n_.train_seconds,
                n_.worker_restarts, n_.dropped_episodes, st.imitation_loss, u.imitation_coef, hash.c_str(), collect_s,
                ct.env_s, ct.policy_s, u.learn_s, ct.learner_cpu_s, ct.worker_cpu_s, u.learn_cpu_s);
  AppendCsv(csv_path_, header, row);
}

// Every `eval_every` updates: a row of eval_log.csv, best.pt at a new best DS. Returns the
// progress line's note ("" without an evaluation).
std::string PpoRun::EvaluateIfDue() {
  if (!s_.evaluate || c_.eval_every <= 0 || n_.update % c_.eval_every != 0) return "";
  const EvalSummary ev = s_.evaluate(policy_);
  char erow[256];
  std::snprintf(erow, sizeof(erow), "%ld,%lld,%.4f,%.4f,%.4f,%d", n_.update, static_cast<long long>(n_.env_steps),
                ev.driving_score, ev.route_completion, ev.infraction_score, ev.episodes);
  AppendCsv(eval_path_, "update,env_steps,driving_score,route_completion,infraction_score,episodes", erow);
  char note[96];
  std::snprintf(note, sizeof(note), " eval DS %.3f RC %.3f", ev.driving_score, ev.route_completion);
  if (ev.driving_score > n_.best_ds) {
    n_.best_ds = ev.driving_score;
    n_.best_update = n_.update;
    Save(best_path_);
  }
  return note;
}

// Not inside the pretraining phase (its rollouts live in memory only); at its end, always, and
// the cloned policy once more as cloned.pt (to score behaviour cloning alone).
void PpoRun::SaveIfDue() {
  if (Pretraining()) return;
  if (c_.pretrain_updates > 0 && n_.update == c_.pretrain_updates) Save(OutPath("cloned.pt"));
  if (n_.update % c_.checkpoint_every == 0 || n_.update >= target_updates_ || n_.update == c_.pretrain_updates)
    Save(last_path_);
}

void PpoRun::PrintProgress(const UpdateOutcome& u, double collect_s, const WindowMeans& w,
                           const std::string& eval_note) const {
  const int T = n_steps_, N = n_envs_;
  const PpoUpdateStats& st = u.stats;
  const double rate = n_.env_steps > 0 ? (T * N) / (collect_s + u.learn_s) : 0;
  const double eta = rate > 0 ? (target_updates_ - n_.update) * (T * N) / rate : 0;
  std::fprintf(stderr,
               "update %ld/%ld  steps %lld  %.0f steps/s (collect %.0f, learn %.0f samples/s)  ETA %s  "
               "return %.1f len %.0f RC %.2f  kl %.4f ent %.3f lr %.2g%s\n",
               n_.update, target_updates_, static_cast<long long>(n_.env_steps), rate, T * N / collect_s,
               st.samples / std::max(u.learn_s, 1e-9), Hms(eta).c_str(), w.mean.ret, w.length, w.mean.route_completion,
               st.kl, st.entropy, n_.learning_rate, eval_note.c_str());
}

// Saves last.pt (and best.pt when no evaluation wrote one), restores the signal handlers.
int PpoRun::Finish() {
  n_.train_seconds = seconds_before_ + Seconds(started_, Clock::now());
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (Pretraining()) {  // nothing of the phase survives in a checkpoint: it runs again whole
    if (!s_.quiet)
      std::fprintf(stderr,
                   "sumodrive train: stopped in the behaviour-cloning phase (update %ld of %d); nothing saved, "
                   "run again (with or without --resume) to start over\n",
                   n_.update, c_.pretrain_updates);
    return status_;
  }
  Save(last_path_);
  if (!s_.quiet && stopped_early_)
    std::fprintf(stderr, "sumodrive train: stopped at update %ld (time budget or signal); run again with --resume\n",
                 n_.update);
  if (!fs::exists(best_path_)) Save(best_path_);  // no evaluation ran yet: the latest policy
  return status_;
}

// ---- collection ----

// The next episode's route, seed and traffic, drawn from the learner's generator.
EpisodeSpec PpoRun::NewSpec() {
  EpisodeSpec e;
  e.route = std::uniform_int_distribution<int>(0, s_.num_routes - 1)(rng_);
  e.seed = rng_() >> 16;
  e.vehicles = std::uniform_int_distribution<int>(c_.vehicles[0], std::max(c_.vehicles[0], c_.vehicles[1]))(rng_);
  e.pedestrians =
      std::uniform_int_distribution<int>(c_.pedestrians[0], std::max(c_.pedestrians[0], c_.pedestrians[1]))(rng_);
  if (c_.start_offset[1] > 0)
    e.start_offset = std::uniform_real_distribution<double>(c_.start_offset[0], c_.start_offset[1])(rng_);
  return e;
}

void PpoRun::ResetEnvs(const std::vector<int>& ids) {
  if (ids.empty()) return;
  std::vector<EpisodeSpec> specs;
  for (std::size_t k = 0; k < ids.size(); ++k) specs.push_back(NewSpec());
  venv_->Reset(ids, specs);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    running_[ids[k]] = {};
    spec_now_[ids[k]] = specs[k];
  }
}

// One row per finished episode (what ended it, where), for plots of the ending mix.
void PpoRun::LogEpisode(int env, const EpisodeStat& e, const char* end) {
  const EpisodeSpec& sp = spec_now_[env];
  char row[256];
  std::snprintf(row, sizeof(row), "%ld,%d,%d,%llu,%d,%d,%.1f,%ld,%.3f,%.4f,%s,%s", n_.update + 1, env, sp.route,
                static_cast<unsigned long long>(sp.seed), sp.vehicles, sp.pedestrians, sp.start_offset, e.length, e.ret,
                e.route_completion, end, Driver(env));
  AppendCsv(episodes_path_, kEpisodesHeader, row);
}

void PpoRun::ClearRolloutMarks() {
  buf_->valid.fill_(1);
  buf_->dones.fill_(0);
  buf_->explore_mask.fill_(0);
  buf_->explore_alpha.fill_(1);
  buf_->explore_beta.fill_(1);
  buf_->expert_mask.fill_(0);
  buf_->policy_mask.fill_(1);
  if (ExpertEnvs() > 0) buf_->policy_mask.slice(1, 0, ExpertEnvs()).fill_(0);  // imitation only
}

// Rollout step t: act in every env, book the results, bootstrap time limits, reset the envs
// whose episode ended.
void PpoRun::CollectStep(int t) {
  StoreObservations(t, all_);
  const auto t0 = Clock::now();
  std::vector<std::array<float, 2>> actions = SampleActions(t, all_);
  DriveExpertEnvs(all_, &actions);
  const auto t1 = Clock::now();
  const std::vector<bool> died = venv_->Step(actions);
  collect_.policy_s += Seconds(t0, t1);
  collect_.env_s += Seconds(t1, Clock::now());
  EndStep(t, all_, died);
}

// With async halves, one half's part of rollout step t (t = n_steps: only the first part):
// wait for its step t - 1 and book it, then draw its actions for step t and start that step.
// Half 0's forward thus runs while half 1's workers step, and the other way round.
void PpoRun::CollectHalfStep(int t, int h) {
  const std::vector<int>& ids = halves_[h];
  if (t > 0) {
    const auto t0 = Clock::now();
    const std::vector<bool> died = venv_->FinishStep(ids);
    collect_.env_s += Seconds(t0, Clock::now());
    EndStep(t - 1, ids, died);
  }
  if (t == n_steps_) return;
  StoreObservations(t, ids);
  const auto t0 = Clock::now();
  std::vector<std::array<float, 2>> actions = SampleActions(t, ids);
  DriveExpertEnvs(ids, &actions);
  venv_->BeginStep(ids, actions);
  collect_.policy_s += Seconds(t0, Clock::now());
}

// Books step t of the listed envs (died[k]: env ids[k]'s worker died), bootstraps their time
// limits and resets those whose episode ended.
void PpoRun::EndStep(int t, const std::vector<int>& ids, const std::vector<bool>& died) {
  std::vector<int> to_reset, truncated;
  const torch::Tensor rewards = buf_->rewards[t];
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const int i = ids[k];
    if (died[k]) {
      DropEpisode(t, i);
      to_reset.push_back(i);
    } else if (BookStep(t, i, rewards, &truncated)) {
      to_reset.push_back(i);
    }
  }
  const auto t2 = Clock::now();
  BootstrapTruncated(truncated, rewards);
  const auto t3 = Clock::now();
  ResetEnvs(to_reset);
  collect_.policy_s += Seconds(t2, t3);
  collect_.env_s += Seconds(t3, Clock::now());
  for (int i : to_reset) ep_start_[i] = t + 1;
}

// The expert-driven envs (0 .. expert_envs-1) among the listed ones execute the autopilot's
// label for their current state instead of the policy's sample (kept in the rollout, which
// masks them out of PPO's terms), except with probability expert_env_policy_prob per step (a
// draw from the learner's generator, only when that probability is positive). actions[k] is
// env ids[k]'s.
void PpoRun::DriveExpertEnvs(const std::vector<int>& ids, std::vector<std::array<float, 2>>* actions) {
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const int i = ids[k];
    if (i >= ExpertEnvs()) continue;
    if (c_.expert_env_policy_prob > 0 &&
        std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < c_.expert_env_policy_prob)
      continue;
    const float* e = venv_->slot(i).expert_action;
    (*actions)[k] = {e[0], e[1]};
  }
}

// Samples step t's actions for the listed envs (a contiguous run), stores them with their
// log-probabilities, values and Betas, and returns them as (acc, steer) in [-1, 1], per listed env.
std::vector<std::array<float, 2>> PpoRun::SampleActions(int t, const std::vector<int>& ids) {
  std::vector<std::array<float, 2>> actions(ids.size());
  auto rows = [&](const torch::Tensor& x) { return x[t].slice(0, ids.front(), ids.back() + 1); };
  c10::InferenceMode no_autograd;  // lighter than NoGradGuard: no version counters, no views tracked
  const PolicyOutput out = policy_->Forward(rows(buf_->bev), rows(buf_->measurements));
  const torch::Tensor x = out.dist.Sample(gen_).to(s_.device);
  rows(buf_->actions).copy_(x);
  rows(buf_->log_probs).copy_(out.dist.LogProb(x).sum(1));
  rows(buf_->values).copy_(out.value);
  rows(buf_->old_alpha).copy_(out.dist.alpha);
  rows(buf_->old_beta).copy_(out.dist.beta);
  const torch::Tensor a = (x * 2 - 1).to(torch::kCPU).contiguous();
  auto A = a.accessor<float, 2>();
  for (std::size_t k = 0; k < ids.size(); ++k) actions[k] = {A[k][0], A[k][1]};
  return actions;
}

// Env i's worker died in step t: its episode's transitions leave the update.
void PpoRun::DropEpisode(int t, int i) {
  buf_->valid.slice(0, ep_start_[i], t + 1).select(1, i).fill_(0);
  buf_->dones[t][i] = 1;
  ++n_.dropped_episodes;
  LogEpisode(i, running_[i], "dropped_worker_died");
}

// Books env i's step t (reward, episode statistics, an ending's exploration marks); returns
// true when its episode ended. Time-limit truncations are added to `truncated`.
bool PpoRun::BookStep(int t, int i, torch::Tensor rewards, std::vector<int>* truncated) {
  const WorkerSlot& sl = venv_->slot(i);
  rewards[i] = sl.reward;
  running_[i].ret += sl.reward;
  running_[i].length += 1;
  running_[i].route_completion = sl.route_completion;
  if (!sl.terminated && !sl.truncated) return false;
  buf_->dones[t][i] = 1;
  const auto end = static_cast<EpisodeEnd>(sl.end);
  if (sl.terminated) buf_->MarkExploration(i, t, ep_start_[i], end, c_.exploration_horizon);
  if (sl.truncated) truncated->push_back(i);
  LogEpisode(i, running_[i], EpisodeEndName(end));
  if (i >= ExpertEnvs()) window_.push_back(running_[i]);  // the policy's episodes only
  if (window_.size() > 100) window_.pop_front();
  ++n_.episodes;
  return true;
}

// A time limit is not a terminal state: the truncated envs' rewards get gamma V(s_T).
void PpoRun::BootstrapTruncated(const std::vector<int>& truncated, torch::Tensor rewards) {
  if (truncated.empty()) return;
  torch::NoGradGuard no_grad;
  torch::Tensor bev, meas;
  CurrentObservations(truncated, &bev, &meas);
  const torch::Tensor v = policy_->Value(bev.to(s_.device), meas.to(s_.device)).to(torch::kCPU);
  for (std::size_t k = 0; k < truncated.size(); ++k)
    rewards[truncated[k]] += static_cast<float>(c_.gamma * v[static_cast<long>(k)].item<double>());
}

// V of every env's observation after the rollout's last step (GAE's bootstrap).
torch::Tensor PpoRun::LastValues() {
  torch::NoGradGuard no_grad;
  torch::Tensor bev, meas;
  CurrentObservations(all_, &bev, &meas);
  return policy_->Value(bev.to(s_.device), meas.to(s_.device));
}

// Copies the listed envs' observations (and, with imitation, the autopilot's labels) into
// rollout step t.
void PpoRun::StoreObservations(int t, const std::vector<int>& ids) {
  for (int i : ids) {
    buf_->bev[t][i].copy_(torch::from_blob(const_cast<std::uint8_t*>(venv_->bev(i)),
                                           {shape_.channels, shape_.height, shape_.width}, torch::kUInt8));
    buf_->measurements[t][i].copy_(
        torch::from_blob(const_cast<float*>(venv_->slot(i).obs_measurements), {shape_.measurements}, torch::kFloat32));
    if (labels_) {
      // The autopilot's action as a point of the Beta's support, kept off its edges (full
      // brake would otherwise pull the policy towards a U-shaped Beta).
      const float* e = venv_->slot(i).expert_action;
      for (int d = 0; d < 2; ++d) buf_->expert_actions[t][i][d] = std::clamp((e[d] + 1.0f) / 2.0f, 0.02f, 0.98f);
      buf_->expert_mask[t][i] = 1.0f;
    }
  }
}

// Scratch observation batch (CPU) of the listed envs, for bootstrap values of truncated
// episodes and of the last step.
void PpoRun::CurrentObservations(const std::vector<int>& ids, torch::Tensor* bev, torch::Tensor* meas) const {
  *bev = torch::empty({static_cast<long>(ids.size()), shape_.channels, shape_.height, shape_.width}, torch::kUInt8);
  *meas = torch::empty({static_cast<long>(ids.size()), shape_.measurements}, torch::kFloat32);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    (*bev)[k].copy_(torch::from_blob(const_cast<std::uint8_t*>(venv_->bev(ids[k])),
                                     {shape_.channels, shape_.height, shape_.width}, torch::kUInt8));
    (*meas)[k].copy_(torch::from_blob(const_cast<float*>(venv_->slot(ids[k]).obs_measurements), {shape_.measurements},
                                      torch::kFloat32));
  }
}

}  // namespace

int TrainPpo(const TrainerSetup& s) {
  if (s.num_routes <= 0) throw ConfigError("", "routes", "no training routes", "give the config routes to train on");
  if (s.ppo.expert_envs < 0 || s.ppo.expert_envs >= s.ppo.n_envs)
    throw ConfigError("", "ppo.expert_envs",
                      "expected 0 <= expert_envs < n_envs, got " + std::to_string(s.ppo.expert_envs),
                      "leave at least one env to the policy");
  if (s.ppo.pretrain_updates > 0 && s.sync && s.sync->ranks() > 1)
    throw ConfigError("", "ppo.pretrain_updates", "behaviour cloning first runs in one process only",
                      "set ppo.pretrain_updates: 0 with several ranks, or train on one");
  if (s.ppo.expert_envs > 0 && s.ppo.imitation_coef <= 0)
    throw ConfigError("", "ppo.expert_envs", "expert-driven envs feed the imitation term only",
                      "set ppo.imitation_coef > 0 or ppo.expert_envs: 0");
  at::set_num_threads(s.ppo.threads);
  fs::create_directories(s.out_dir);
  return PpoRun(s).Run();
}

}  // namespace sd
