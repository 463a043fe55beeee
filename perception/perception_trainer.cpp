#include "perception/perception_trainer.hpp"

#include <ATen/CPUGeneratorImpl.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>

#include "core/config_error.hpp"
#include "perception/perception_checkpoint.hpp"

namespace sd {
namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

torch::Device ParseTorchDevice(const std::string& name, const std::string& source) {
  if (name == "cpu") return torch::kCPU;
  if (name == "cuda") {
    if (!torch::cuda::is_available())
      throw ConfigError(source, "train.device", "cuda requested but this LibTorch build has no CUDA device",
                        "use device: cpu");
    return torch::kCUDA;
  }
  throw ConfigError(source, "train.device", "unknown device '" + name + "'", "use cpu or cuda");
}

double ScheduledLearningRate(const PerceptionTrainConfig& c, std::int64_t step, std::int64_t total) {
  if (c.schedule != "onecycle" || total <= 1) return c.lr;
  const double start = c.lr / c.div_factor, end = start / c.final_div_factor;
  const double warm = std::max(1.0, c.pct_start * static_cast<double>(total));
  const double t = static_cast<double>(step);
  auto cosine = [](double a, double b, double f) { return b + 0.5 * (a - b) * (1.0 + std::cos(M_PI * f)); };
  if (t < warm) return cosine(start, c.lr, t / warm);
  return cosine(c.lr, end, std::min(1.0, (t - warm) / std::max(1.0, static_cast<double>(total) - warm)));
}

namespace {

void Flatten(const json& j, const std::string& prefix, std::vector<std::pair<std::string, double>>& out) {
  if (j.is_number()) {
    out.emplace_back(prefix, j.get<double>());
  } else if (j.is_object()) {
    for (const auto& [k, v] : j.items()) Flatten(v, prefix.empty() ? k : prefix + "." + k, out);
  }
}

std::string FormatDuration(double s) {
  char buf[32];
  const long t = static_cast<long>(s);
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

// Keeps the header and the rows whose first column (step) is <= `last_step`: a resumed run
// re-trains the steps after its checkpoint, so their old rows go.
void TrimCsv(const fs::path& file, std::int64_t last_step) {
  if (!fs::exists(file)) return;
  std::ifstream in(file);
  std::string line, out;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {
      out += line + "\n";
      header = false;
      continue;
    }
    try {
      if (std::stoll(line.substr(0, line.find(','))) <= last_step) out += line + "\n";
    } catch (const std::exception&) {
    }
  }
  in.close();
  std::ofstream(file, std::ios::trunc) << out;
}

class CsvLog {
 public:
  explicit CsvLog(fs::path file) : file_(std::move(file)) {
    has_header_ = fs::exists(file_) && fs::file_size(file_) > 0;
  }
  void Row(const std::vector<std::pair<std::string, double>>& cols) {
    std::ofstream out(file_, std::ios::app);
    if (!has_header_) {
      for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i].first;
      out << "\n";
      has_header_ = true;
    }
    for (std::size_t i = 0; i < cols.size(); ++i) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.8g", cols[i].second);
      out << (i ? "," : "") << buf;
    }
    out << "\n";
  }

 private:
  fs::path file_;
  bool has_header_ = false;
};

std::vector<std::int64_t> Spread(std::int64_t n, std::int64_t k) {
  std::vector<std::int64_t> out;
  if (k <= 0 || k >= n) {
    for (std::int64_t i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  for (std::int64_t i = 0; i < k; ++i) out.push_back(i * n / k);
  return out;
}

json TorchRngState() {
  at::Generator gen = at::detail::getDefaultCPUGenerator();
  torch::Tensor s = gen.get_state();
  const auto* p = s.data_ptr<std::uint8_t>();
  return std::vector<std::uint8_t>(p, p + s.numel());
}

void SetTorchRngState(const json& j) {
  std::vector<std::uint8_t> v = j.get<std::vector<std::uint8_t>>();
  torch::Tensor s = torch::from_blob(v.data(), {static_cast<int64_t>(v.size())}, torch::kUInt8).clone();
  at::Generator gen = at::detail::getDefaultCPUGenerator();
  gen.set_state(s);
}

}  // namespace

json EvaluatePerception(PerceptionTask& task, const DatasetReader& reader, torch::Device device, int batch_size,
                        std::int64_t max_frames, bool quiet) {
  BatchLoaderOptions lo;
  lo.batch_size = batch_size;
  lo.shuffle = false;
  lo.with_bev = task.needs().bev;
  lo.decode_cameras = task.needs().cameras;
  lo.subset = Spread(reader.size(), max_frames);
  BatchLoader loader(reader, lo);
  task.module()->eval();
  task.ResetMetrics();
  loader.StartEpoch(0);
  Batch batch;
  std::int64_t done = 0;
  const auto t0 = Clock::now();
  auto last = t0;
  while (loader.Next(batch)) {
    task.AccumulateMetrics(batch, device);
    done += batch.size;
    const auto now = Clock::now();
    if (!quiet && std::chrono::duration<double>(now - last).count() > 10) {
      const double rate = done / std::chrono::duration<double>(now - t0).count();
      std::fprintf(stderr, "eval: %lld/%zu frames, %.1f frames/s, ETA %s\n", static_cast<long long>(done),
                   lo.subset.size(), rate, FormatDuration((lo.subset.size() - done) / std::max(rate, 1e-9)).c_str());
      last = now;
    }
  }
  task.module()->train();
  return task.Metrics();
}

namespace {

// Throws when `out` holds a run and this is not a resume; creates it; sets LibTorch's threads
// and seed.
void PrepareRun(const fs::path& out, const fs::path& last_path, const PerceptionTrainConfig& c,
                const PerceptionTrainOptions& o) {
  if (fs::exists(last_path) && !o.resume)
    throw ConfigError(last_path.string(), "--out", "a training run already exists here",
                      "pass --resume to continue it, or choose another --out");
  fs::create_directories(out);
  at::set_num_threads(std::max(1, c.threads));
  torch::manual_seed(c.seed);
}

// Throws unless the training split has frames; checks both splits against the task.
void CheckSplits(PerceptionTask& task, const DatasetReader& train, const DatasetReader& val,
                 const PerceptionTrainOptions& o) {
  if (train.size() == 0)
    throw ConfigError(o.data_dir, "split", "the dataset has no training frames", "collect more episodes");
  task.CheckDataset(train);
  if (val.size() > 0) task.CheckDataset(val);
}

// The training loader's options: every frame_stride-th training frame, shuffled by the seed.
BatchLoaderOptions TrainLoaderOptions(const PerceptionTask& task, const PerceptionTrainConfig& c,
                                      const DatasetReader& train) {
  BatchLoaderOptions lo;
  lo.batch_size = c.batch_size;
  lo.seed = c.seed;
  lo.drop_last = true;
  lo.with_bev = task.needs().bev;
  lo.decode_cameras = task.needs().cameras;
  for (std::int64_t i = 0; i < train.size(); i += std::max(1, c.frame_stride)) lo.subset.push_back(i);
  return lo;
}

// The planned number of steps (train.max_steps, or the epochs' batches).
std::int64_t PlannedSteps(const PerceptionTrainConfig& c, const PerceptionTrainOptions& o, const BatchLoader& loader) {
  const std::int64_t per_epoch = loader.batches_per_epoch();
  if (per_epoch == 0)
    throw ConfigError(o.data_dir, "train.batch_size", "fewer training frames than one batch", "lower batch_size");
  return c.max_steps > 0 ? c.max_steps : per_epoch * c.epochs;
}

// What a training run works with, set up by TrainPerception.
struct TrainingSetup {
  const DatasetReader& train;
  const DatasetReader& val;
  BatchLoader& loader;
  const BatchLoaderOptions& loader_options;
  torch::optim::AdamW& opt;
  torch::Device device;
  std::int64_t total;  // planned steps
};

// The training loop of TrainPerception and its state: counters, RNG, best and last metrics,
// the logs and the checkpoints of OUT.
class TrainingRun {
 public:
  TrainingRun(PerceptionTask& task, const PerceptionTrainConfig& c, const PerceptionTrainOptions& o,
              const TrainingSetup& s)
      : task_(task),
        c_(c),
        o_(o),
        s_(s),
        out_(o.out_dir),
        last_path_(out_ / "last.pt"),
        best_path_(out_ / "best.pt"),
        rng_(c.seed * 0x9E3779B97F4A7C15ULL + 17) {}

  // Resumes from last.pt (on --resume when it exists) or warm-starts from train.init_from, then
  // opens the logs (their rows after the resumed step dropped).
  void Start() {
    if (o_.resume && fs::exists(last_path_)) {
      Resume();
    } else if (!c_.init_from.empty()) {
      WarmStart();
    }
    TrimCsv(out_ / "train_log.csv", step_);
    TrimCsv(out_ / "eval_log.csv", step_);
    train_log_.emplace(out_ / "train_log.csv");
    eval_log_.emplace(out_ / "eval_log.csv");
    t0_ = Clock::now();
  }

  // Trains to the planned steps or the time budget, evaluates at the end, saves last.pt.
  PerceptionTrainResult Run() {
    last_ckpt_ = Clock::now();
    last_print_ = Clock::now();
    rate_t0_ = Clock::now();
    bool out_of_time = false;
    while (step_ < s_.total && !out_of_time) {
      out_of_time = RunEpoch();
      if (!out_of_time && step_ < s_.total) {
        ++epoch_;
        batch_in_epoch_ = 0;
      }
    }
    return Finish();
  }

 private:
  void Resume() {
    const json meta = LoadPerceptionCheckpoint(last_path_.string(), task_, &s_.opt);
    const json& t = meta.at("training");
    step_ = t.at("step");
    epoch_ = t.at("epoch");
    batch_in_epoch_ = t.at("batch_in_epoch");
    elapsed_before_ = t.at("elapsed_s");
    best_score_ = t.value("best_score", -1e30);
    best_metrics_ = t.value("best_metrics", json());
    std::istringstream(t.at("rng").get<std::string>()) >> rng_;
    SetTorchRngState(t.at("torch_rng"));
    if (t.value("seed", c_.seed) != c_.seed || t.value("planned_steps", s_.total) != s_.total)
      throw ConfigError(last_path_.string(), "train",
                        "the run was started with another seed or step plan (seed " + t.value("seed", json()).dump() +
                            ", planned_steps " + t.value("planned_steps", json()).dump() + ")",
                        "resume with the same config, or start a new --out");
    if (!o_.quiet)
      std::fprintf(stderr, "train-perception: resuming %s at step %lld\n", last_path_.c_str(),
                   static_cast<long long>(step_));
  }

  void WarmStart() {
    const auto [copied, total_tensors] = LoadMatchingTensors(c_.init_from, task_);
    if (copied == 0)
      throw ConfigError(c_.init_from, "train.init_from", "no tensor of this checkpoint matches the model",
                        "warm-start from a checkpoint of the same model type and backbone");
    if (!o_.quiet)
      std::fprintf(stderr, "train-perception: warm start from %s (%d of %d tensors)\n", c_.init_from.c_str(), copied,
                   total_tensors);
  }

  // Training wall time over all resumes (s).
  double Elapsed() const { return elapsed_before_ + std::chrono::duration<double>(Clock::now() - t0_).count(); }

  // The trainer's counters and state, as stored in the checkpoints' meta.training.
  json TrainingJson() const {
    std::ostringstream rs;
    rs << rng_;
    return json{{"step", step_},
                {"epoch", epoch_},
                {"batch_in_epoch", batch_in_epoch_},
                {"elapsed_s", Elapsed()},
                {"planned_steps", s_.total},
                {"seed", c_.seed},
                {"best_score", best_score_},
                {"best_metrics", best_metrics_},
                {"last_metrics", last_metrics_},
                {"rng", rs.str()},
                {"torch_rng", TorchRngState()},
                {"data", o_.data_dir},
                {"config", o_.config_text},
                {"train_frames", static_cast<std::int64_t>(s_.loader_options.subset.size())}};
  }

  void SaveLast() { SavePerceptionCheckpoint(last_path_.string(), task_, &s_.opt, TrainingJson()); }

  // Validates (after calibrating on training frames when the task calibrates), logs the row,
  // and saves best.pt when the score improved. Nothing without validation frames.
  void Evaluate() {
    if (s_.val.size() == 0) return;
    if (task_.calibrates()) {
      EvaluatePerception(task_, s_.train, s_.device, c_.batch_size, c_.eval_frames);  // calibration on training frames
      task_.AdoptCalibration();
    }
    last_metrics_ = EvaluatePerception(task_, s_.val, s_.device, c_.batch_size, c_.eval_frames);
    const double score = task_.Score(last_metrics_);
    std::vector<std::pair<std::string, double>> cols = {
        {"step", static_cast<double>(step_)}, {"elapsed_s", Elapsed()}, {"score", score}};
    Flatten(last_metrics_, "", cols);
    eval_log_->Row(cols);
    if (!o_.quiet)
      std::fprintf(stderr, "eval at step %lld: score %.4f  %s\n", static_cast<long long>(step_), score,
                   last_metrics_.dump().c_str());
    if (score > best_score_) {
      best_score_ = score;
      best_metrics_ = last_metrics_;
      SavePerceptionCheckpoint(best_path_.string(), task_, nullptr, TrainingJson());
    }
  }

  // Trains on the rest of epoch `epoch_`; true when the time budget ran out.
  bool RunEpoch() {
    s_.loader.StartEpoch(static_cast<int>(epoch_), batch_in_epoch_);
    Batch batch;
    while (step_ < s_.total && s_.loader.Next(batch)) {
      if (TrainOnBatch(batch)) return true;
    }
    return false;
  }

  // One step on `batch` with its log row, progress line, validation and checkpoint when due;
  // true when the time budget ran out.
  bool TrainOnBatch(const Batch& batch) {
    const double lr = ScheduledLearningRate(c_, step_, s_.total);
    TaskStats stats;
    const torch::Tensor loss = OptimiserStep(batch, lr, stats);
    ++step_;
    ++batch_in_epoch_;
    samples_since_ += batch.size;
    const double now_s = std::chrono::duration<double>(Clock::now() - rate_t0_).count();
    const double rate = samples_since_ / std::max(now_s, 1e-9);
    if (c_.log_every_step) LogStep(lr, loss, stats, rate);
    if (!o_.quiet && std::chrono::duration<double>(Clock::now() - last_print_).count() > 15)
      PrintProgress(lr, loss, rate);
    if (c_.eval_every_steps > 0 && step_ % c_.eval_every_steps == 0 && step_ < s_.total) Evaluate();
    if (std::chrono::duration<double>(Clock::now() - last_ckpt_).count() > c_.checkpoint_every_s) {
      SaveLast();
      last_ckpt_ = Clock::now();
    }
    return c_.time_budget_s > 0 && Elapsed() >= c_.time_budget_s;
  }

  // Sets the learning rate, computes the loss and its gradients (clipped) and steps Adam(W).
  torch::Tensor OptimiserStep(const Batch& batch, double lr, TaskStats& stats) {
    for (auto& g : s_.opt.param_groups()) static_cast<torch::optim::AdamWOptions&>(g.options()).lr(lr);
    s_.opt.zero_grad();
    const torch::Tensor loss = task_.Loss(batch, s_.device, rng_, stats);
    if (!std::isfinite(loss.item<double>()))
      throw std::runtime_error("train-perception: the loss became " + std::to_string(loss.item<double>()) +
                               " at step " + std::to_string(step_) + " (lower train.lr)");
    loss.backward();
    if (c_.grad_clip > 0) torch::nn::utils::clip_grad_norm_(task_.module()->parameters(), c_.grad_clip);
    s_.opt.step();
    return loss;
  }

  void LogStep(double lr, const torch::Tensor& loss, const TaskStats& stats, double rate) {
    std::vector<std::pair<std::string, double>> cols = {{"step", static_cast<double>(step_)},
                                                        {"epoch", static_cast<double>(epoch_)},
                                                        {"lr", lr},
                                                        {"loss", loss.item<double>()}};
    for (const auto& [k, v] : stats) cols.emplace_back(k, v);
    cols.emplace_back("samples_per_s", rate);
    cols.emplace_back("elapsed_s", Elapsed());
    train_log_->Row(cols);
  }

  void PrintProgress(double lr, const torch::Tensor& loss, double rate) {
    const double eta = (s_.total - step_) * c_.batch_size / std::max(rate, 1e-9);
    std::fprintf(stderr,
                 "train-perception %s: step %lld/%lld (%.1f %%) epoch %lld loss %.4f lr %.2e  %.1f samples/s  ETA %s\n",
                 task_.model_type().c_str(), static_cast<long long>(step_), static_cast<long long>(s_.total),
                 100.0 * step_ / s_.total, static_cast<long long>(epoch_), loss.item<double>(), lr, rate,
                 FormatDuration(eta).c_str());
    last_print_ = Clock::now();
  }

  PerceptionTrainResult Finish() {
    PerceptionTrainResult result;
    result.planned_steps = s_.total;
    result.finished = step_ >= s_.total;
    if (result.finished) Evaluate();
    SaveLast();
    result.steps = step_;
    result.elapsed_s = Elapsed();
    result.last_metrics = last_metrics_;
    result.best_metrics = best_metrics_;
    if (!o_.quiet)
      std::fprintf(stderr, "train-perception %s: %s after %lld steps, %s of training\n", task_.model_type().c_str(),
                   result.finished ? "finished" : "stopped by train.time_budget_s (resume with --resume)",
                   static_cast<long long>(step_), FormatDuration(result.elapsed_s).c_str());
    return result;
  }

  PerceptionTask& task_;
  const PerceptionTrainConfig& c_;
  const PerceptionTrainOptions& o_;
  const TrainingSetup& s_;
  const fs::path out_, last_path_, best_path_;
  std::int64_t step_ = 0, epoch_ = 0, batch_in_epoch_ = 0;
  double elapsed_before_ = 0, best_score_ = -1e30;
  std::mt19937_64 rng_;  // the task's augmentation draws
  json best_metrics_, last_metrics_;
  std::optional<CsvLog> train_log_, eval_log_;
  Clock::time_point t0_, last_ckpt_, last_print_, rate_t0_;
  std::int64_t samples_since_ = 0;  // samples trained on since rate_t0_ (this run)
};

}  // namespace

PerceptionTrainResult TrainPerception(PerceptionTask& task, const PerceptionTrainConfig& c,
                                      const PerceptionTrainOptions& o) {
  const fs::path out(o.out_dir);
  PrepareRun(out, out / "last.pt", c, o);
  const torch::Device device = ParseTorchDevice(c.device, o.config_file);
  const DatasetReader train(o.data_dir, "train", o.quiet), val(o.data_dir, "validation", o.quiet);
  CheckSplits(task, train, val, o);
  const BatchLoaderOptions lo = TrainLoaderOptions(task, c, train);
  BatchLoader loader(train, lo);
  const std::int64_t total = PlannedSteps(c, o, loader);
  task.module()->to(device);
  task.module()->train();
  torch::optim::AdamW opt(task.module()->parameters(), torch::optim::AdamWOptions(c.lr).weight_decay(c.weight_decay));
  const TrainingSetup setup{train, val, loader, lo, opt, device, total};
  TrainingRun run(task, c, o, setup);
  run.Start();
  return run.Run();
}

}  // namespace sd
