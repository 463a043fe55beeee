#include "perception/perception_trainer.hpp"

#include <ATen/CPUGeneratorImpl.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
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
  explicit CsvLog(fs::path file) : file_(std::move(file)) { has_header_ = fs::exists(file_) && fs::file_size(file_) > 0; }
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

PerceptionTrainResult TrainPerception(PerceptionTask& task, const PerceptionTrainConfig& c,
                                      const PerceptionTrainOptions& o) {
  const fs::path out(o.out_dir);
  const fs::path last_path = out / "last.pt", best_path = out / "best.pt";
  if (fs::exists(last_path) && !o.resume)
    throw ConfigError(last_path.string(), "--out", "a training run already exists here",
                      "pass --resume to continue it, or choose another --out");
  fs::create_directories(out);
  at::set_num_threads(std::max(1, c.threads));
  torch::manual_seed(c.seed);
  const torch::Device device = ParseTorchDevice(c.device, o.config_file);

  const DatasetReader train(o.data_dir, "train", o.quiet), val(o.data_dir, "validation", o.quiet);
  if (train.size() == 0)
    throw ConfigError(o.data_dir, "split", "the dataset has no training frames", "collect more episodes");
  task.CheckDataset(train);
  if (val.size() > 0) task.CheckDataset(val);

  BatchLoaderOptions lo;
  lo.batch_size = c.batch_size;
  lo.seed = c.seed;
  lo.drop_last = true;
  lo.with_bev = task.needs().bev;
  lo.decode_cameras = task.needs().cameras;
  for (std::int64_t i = 0; i < train.size(); i += std::max(1, c.frame_stride)) lo.subset.push_back(i);
  BatchLoader loader(train, lo);
  const std::int64_t per_epoch = loader.batches_per_epoch();
  if (per_epoch == 0)
    throw ConfigError(o.data_dir, "train.batch_size", "fewer training frames than one batch", "lower batch_size");
  const std::int64_t total = c.max_steps > 0 ? c.max_steps : per_epoch * c.epochs;

  task.module()->to(device);
  task.module()->train();
  torch::optim::AdamW opt(task.module()->parameters(),
                          torch::optim::AdamWOptions(c.lr).weight_decay(c.weight_decay));
  std::int64_t step = 0, epoch = 0, batch_in_epoch = 0;
  double elapsed_before = 0, best_score = -1e30;
  std::mt19937_64 rng(c.seed * 0x9E3779B97F4A7C15ULL + 17);
  json best_metrics, last_metrics;
  if (o.resume && fs::exists(last_path)) {
    const json meta = LoadPerceptionCheckpoint(last_path.string(), task, &opt);
    const json& t = meta.at("training");
    step = t.at("step");
    epoch = t.at("epoch");
    batch_in_epoch = t.at("batch_in_epoch");
    elapsed_before = t.at("elapsed_s");
    best_score = t.value("best_score", -1e30);
    best_metrics = t.value("best_metrics", json());
    std::istringstream(t.at("rng").get<std::string>()) >> rng;
    SetTorchRngState(t.at("torch_rng"));
    if (t.value("seed", c.seed) != c.seed || t.value("planned_steps", total) != total)
      throw ConfigError(last_path.string(), "train",
                        "the run was started with another seed or step plan (seed " + t.value("seed", json()).dump() +
                            ", planned_steps " + t.value("planned_steps", json()).dump() + ")",
                        "resume with the same config, or start a new --out");
    if (!o.quiet) std::fprintf(stderr, "train-perception: resuming %s at step %lld\n", last_path.c_str(), static_cast<long long>(step));
  }
  if (!(o.resume && fs::exists(last_path)) && !c.init_from.empty()) {
    const auto [copied, total_tensors] = LoadMatchingTensors(c.init_from, task);
    if (copied == 0)
      throw ConfigError(c.init_from, "train.init_from", "no tensor of this checkpoint matches the model",
                        "warm-start from a checkpoint of the same model type and backbone");
    if (!o.quiet)
      std::fprintf(stderr, "train-perception: warm start from %s (%d of %d tensors)\n", c.init_from.c_str(), copied,
                   total_tensors);
  }
  TrimCsv(out / "train_log.csv", step);
  TrimCsv(out / "eval_log.csv", step);
  CsvLog train_log(out / "train_log.csv"), eval_log(out / "eval_log.csv");

  const auto t0 = Clock::now();
  auto elapsed = [&] { return elapsed_before + std::chrono::duration<double>(Clock::now() - t0).count(); };
  auto training_json = [&] {
    std::ostringstream rs;
    rs << rng;
    return json{{"step", step},          {"epoch", epoch},
                {"batch_in_epoch", batch_in_epoch}, {"elapsed_s", elapsed()},
                {"planned_steps", total}, {"seed", c.seed},
                {"best_score", best_score}, {"best_metrics", best_metrics},
                {"last_metrics", last_metrics}, {"rng", rs.str()},
                {"torch_rng", TorchRngState()}, {"data", o.data_dir},
                {"config", o.config_text}, {"train_frames", static_cast<std::int64_t>(lo.subset.size())}};
  };
  auto save_last = [&] { SavePerceptionCheckpoint(last_path.string(), task, &opt, training_json()); };
  auto evaluate = [&] {
    if (val.size() == 0) return;
    if (task.calibrates()) {
      EvaluatePerception(task, train, device, c.batch_size, c.eval_frames);  // calibration on training frames
      task.AdoptCalibration();
    }
    last_metrics = EvaluatePerception(task, val, device, c.batch_size, c.eval_frames);
    const double score = task.Score(last_metrics);
    std::vector<std::pair<std::string, double>> cols = {{"step", static_cast<double>(step)}, {"elapsed_s", elapsed()}, {"score", score}};
    Flatten(last_metrics, "", cols);
    eval_log.Row(cols);
    if (!o.quiet) std::fprintf(stderr, "eval at step %lld: score %.4f  %s\n", static_cast<long long>(step), score, last_metrics.dump().c_str());
    if (score > best_score) {
      best_score = score;
      best_metrics = last_metrics;
      SavePerceptionCheckpoint(best_path.string(), task, nullptr, training_json());
    }
  };

  PerceptionTrainResult result;
  result.planned_steps = total;
  auto last_ckpt = Clock::now(), last_print = Clock::now();
  std::int64_t samples_since = 0;
  auto rate_t0 = Clock::now();
  bool out_of_time = false;
  while (step < total && !out_of_time) {
    loader.StartEpoch(static_cast<int>(epoch), batch_in_epoch);
    Batch batch;
    while (step < total && loader.Next(batch)) {
      const double lr = ScheduledLearningRate(c, step, total);
      for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamWOptions&>(g.options()).lr(lr);
      TaskStats stats;
      opt.zero_grad();
      const torch::Tensor loss = task.Loss(batch, device, rng, stats);
      if (!std::isfinite(loss.item<double>()))
        throw std::runtime_error("train-perception: the loss became " + std::to_string(loss.item<double>()) +
                                 " at step " + std::to_string(step) + " (lower train.lr)");
      loss.backward();
      if (c.grad_clip > 0) torch::nn::utils::clip_grad_norm_(task.module()->parameters(), c.grad_clip);
      opt.step();
      ++step;
      ++batch_in_epoch;
      samples_since += batch.size;
      const double now_s = std::chrono::duration<double>(Clock::now() - rate_t0).count();
      const double rate = samples_since / std::max(now_s, 1e-9);
      if (c.log_every_step) {
        std::vector<std::pair<std::string, double>> cols = {
            {"step", static_cast<double>(step)}, {"epoch", static_cast<double>(epoch)}, {"lr", lr},
            {"loss", loss.item<double>()}};
        for (const auto& [k, v] : stats) cols.emplace_back(k, v);
        cols.emplace_back("samples_per_s", rate);
        cols.emplace_back("elapsed_s", elapsed());
        train_log.Row(cols);
      }
      if (!o.quiet && std::chrono::duration<double>(Clock::now() - last_print).count() > 15) {
        const double eta = (total - step) * c.batch_size / std::max(rate, 1e-9);
        std::fprintf(stderr, "train-perception %s: step %lld/%lld (%.1f %%) epoch %lld loss %.4f lr %.2e  %.1f samples/s  ETA %s\n",
                     task.model_type().c_str(), static_cast<long long>(step), static_cast<long long>(total),
                     100.0 * step / total, static_cast<long long>(epoch), loss.item<double>(), lr, rate,
                     FormatDuration(eta).c_str());
        last_print = Clock::now();
      }
      if (c.eval_every_steps > 0 && step % c.eval_every_steps == 0 && step < total) evaluate();
      if (std::chrono::duration<double>(Clock::now() - last_ckpt).count() > c.checkpoint_every_s) {
        save_last();
        last_ckpt = Clock::now();
      }
      if (c.time_budget_s > 0 && elapsed() >= c.time_budget_s) {
        out_of_time = true;
        break;
      }
    }
    if (!out_of_time && step < total) {
      ++epoch;
      batch_in_epoch = 0;
    }
  }
  result.finished = step >= total;
  if (result.finished) evaluate();
  save_last();
  result.steps = step;
  result.elapsed_s = elapsed();
  result.last_metrics = last_metrics;
  result.best_metrics = best_metrics;
  if (!o.quiet)
    std::fprintf(stderr, "train-perception %s: %s after %lld steps, %s of training\n", task.model_type().c_str(),
                 result.finished ? "finished" : "stopped by train.time_budget_s (resume with --resume)",
                 static_cast<long long>(step), FormatDuration(result.elapsed_s).c_str());
  return result;
}

}  // namespace sd
