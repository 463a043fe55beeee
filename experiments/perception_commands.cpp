#include "experiments/perception_commands.hpp"

#include <torch/torch.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include "core/config_error.hpp"
#include "experiments/data_dir.hpp"
#include "experiments/experiment_config.hpp"
#include "experiments/yaml_json.hpp"
#include "experiments/yaml_reader.hpp"
#include "perception/camera_rig_json.hpp"
#include "perception/dataset/dataset_reader.hpp"
#include "perception/json_config.hpp"
#include "perception/localization_eval.hpp"
#include "perception/perception_checkpoint.hpp"
#include "perception/perception_task_factory.hpp"
#include "perception/perception_trainer.hpp"

namespace sd {
namespace fs = std::filesystem;
using nlohmann::json;

std::string DefaultPerceptionConfig(const std::string& model) {
  return DataPath("experiments/configs/perception_" + model + ".yaml");
}

namespace {

void RequireModel(const std::string& model, bool allow_localization) {
  std::vector<std::string> types = PerceptionModelTypes();
  if (allow_localization) types.push_back("localization");
  if (std::find(types.begin(), types.end(), model) == types.end()) {
    std::string list;
    for (const auto& t : types) list += (list.empty() ? "" : ", ") + t;
    throw ConfigError("", "--model", "unknown model '" + model + "'", "use one of: " + list);
  }
}

std::string ReadText(const std::string& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// train.*: each number finite and in its documented range (experiments/configs/README.md).
void ReadTrainNumbers(YamlReader& y, PerceptionTrainConfig& c) {
  auto number = [&](const char* key, double& v, double lo, double hi, const char* unit, bool open_lo = false) {
    if (y.Read(std::string("train.") + key, v))
      CheckRange(y.file(), std::string("train.") + key, v, lo, hi, unit, open_lo);
  };
  auto integer = [&](const char* key, int& v, double lo, double hi, const char* unit) {
    if (y.Read(std::string("train.") + key, v)) CheckRange(y.file(), std::string("train.") + key, v, lo, hi, unit);
  };
  integer("epochs", c.epochs, 0, 1e6, "epochs");
  integer("batch_size", c.batch_size, 1, 4096, "frames");
  number("lr", c.lr, 0, 1, "", true);
  number("pct_start", c.pct_start, 0, 1, "", true);
  number("div_factor", c.div_factor, 1, 1e6, "");
  number("final_div_factor", c.final_div_factor, 1, 1e9, "");
  number("weight_decay", c.weight_decay, 0, 1, "");
  number("grad_clip", c.grad_clip, 0, 1e6, "(0 = off)");
  int max_steps = 0, seed = static_cast<int>(c.seed);
  integer("max_steps", max_steps, 0, 1e9, "steps (0 = epochs x batches)");
  c.max_steps = max_steps;
  number("time_budget_s", c.time_budget_s, 0, 1e8, "s (0 = none)");
  integer("threads", c.threads, 1, 1024, "threads");
  integer("seed", seed, 0, std::numeric_limits<int>::max(), "");
  c.seed = static_cast<std::uint64_t>(seed);
  integer("frame_stride", c.frame_stride, 1, 1e6, "frames");
  integer("eval_every_steps", c.eval_every_steps, 0, 1e9, "steps (0 = only at the end)");
  integer("eval_frames", c.eval_frames, 0, 1e9, "frames (0 = all)");
  number("checkpoint_every_s", c.checkpoint_every_s, 0, 1e6, "s", true);
}

PerceptionTrainConfig ReadTrainConfig(YamlReader& y) {
  PerceptionTrainConfig c;
  y.Read("train.schedule", c.schedule);
  ReadTrainNumbers(y, c);
  y.Read("train.device", c.device);
  if (y.Read("train.init_from", c.init_from) && !c.init_from.empty() && fs::path(c.init_from).is_relative() &&
      !fs::exists(c.init_from))
    c.init_from = (fs::path(y.dir()) / c.init_from).string();
  if (c.schedule != "onecycle" && c.schedule != "constant")
    throw ConfigError(y.file(), "train.schedule", "unknown schedule '" + c.schedule + "'", "use onecycle or constant");
  if (c.epochs < 1 && c.max_steps <= 0) throw ConfigError(y.file(), "train.epochs", "must be at least 1");
  return c;
}

std::string SplitName(const std::string& split) {
  if (split == "val" || split == "validation") return "validation";
  if (split == "train" || split == "all") return split;
  throw ConfigError("", "--split", "unknown split '" + split + "'", "use val, train or all");
}

}  // namespace

int RunTrainPerception(const TrainPerceptionOptions& o) {
  RequireModel(o.model, false);
  const std::string file = o.config_file.empty() ? DefaultPerceptionConfig(o.model) : o.config_file;
  if (!fs::exists(file)) throw ConfigError(file, "--config", "file not found");
  YamlReader y(file);
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, "", std::string("not valid YAML: ") + e.what());
  }
  const std::string declared = root["model_type"] ? root["model_type"].as<std::string>() : o.model;
  y.Consume("model_type");
  if (declared != o.model)
    throw ConfigError(file, "model_type",
                      "the config is for the '" + declared + "' model, --model is '" + o.model + "'",
                      "pass --model " + declared + " or the config of " + o.model);
  json model = root["model"] ? YamlToJson(root["model"]) : json::object();
  y.Consume("model");
  PerceptionTrainConfig train = ReadTrainConfig(y);
  y.RejectUnused();
  if (o.time_budget_s >= 0) train.time_budget_s = o.time_budget_s;

  // Camera models take the dataset's rig unless the config names one.
  const DatasetReader probe(o.data_dir, "all", true);
  if (probe.episodes() == 0)
    throw ConfigError(o.data_dir, "--data", "no readable episode in the dataset folder",
                      "collect one with `sumodrive collect --out DIR`");
  if ((o.model == "bev") && !model.contains("cameras"))
    model["cameras"] = CameraRigToJson(EpisodeCameraRig(probe.episode_meta(0), o.data_dir));

  torch::manual_seed(train.seed);  // initial weights from the config's seed
  auto task = MakePerceptionTask(o.model, model, file);
  PerceptionTrainOptions to;
  to.data_dir = o.data_dir;
  to.out_dir = o.out_dir;
  to.resume = o.resume;
  to.quiet = o.quiet;
  to.config_text = ReadText(file);
  to.config_file = file;
  const PerceptionTrainResult r = TrainPerception(*task, train, to);
  if (!o.quiet && !r.best_metrics.is_null()) {
    std::fprintf(stderr, "best validation (%s): %s\n", (fs::path(o.out_dir) / "best.pt").c_str(),
                 r.best_metrics.dump().c_str());
  }
  return 0;
}

int RunEvalPerception(const EvalPerceptionOptions& o) {
  RequireModel(o.model, true);
  const std::string split = SplitName(o.split);
  at::set_num_threads(std::max(1, o.threads));
  json metrics;
  std::string table;
  if (o.model == "localization") {
    LocalizationEvalConfig lc;
    if (!o.config_file.empty()) {
      YamlReader y(o.config_file);
      YAML::Node root = YAML::LoadFile(o.config_file);
      JsonConfig jc(root["localization"] ? YamlToJson(root["localization"]) : json::object(), o.config_file,
                    "localization");
      lc.Read(jc);
      jc.RejectUnused();
      y.Consume("localization");
      y.RejectUnused();
    }
    const DatasetReader reader(o.data_dir, split, o.json);
    if (reader.size() == 0)
      throw ConfigError(o.data_dir, "--split", "the " + o.split + " split has no frames", "use --split all");
    const LocalizationResult r = EvaluateLocalization(reader, lc);
    metrics = r.ToJson();
    table = r.Table();
  } else {
    if (o.ckpt.empty())
      throw ConfigError(
          "", "--ckpt", "required for --model " + o.model,
          "e.g. --ckpt experiments/models/" + std::string(o.model == "bev" ? "bev_static" : o.model) + ".pt");
    auto task = LoadPerceptionModel(o.ckpt, o.model, torch::kCPU);
    const DatasetReader reader(o.data_dir, split, o.json);
    if (reader.size() == 0)
      throw ConfigError(o.data_dir, "--split", "the " + o.split + " split has no frames", "use --split all");
    task->CheckDataset(reader);
    metrics = EvaluatePerception(*task, reader, torch::kCPU, o.batch_size, o.max_frames, o.json);
    table = task->MetricsTable();
    metrics["checkpoint"] = o.ckpt;
  }
  metrics["data"] = o.data_dir;
  metrics["split"] = o.split;
  if (o.json) {
    std::printf("%s\n", metrics.dump().c_str());
  } else {
    std::printf("%s on %s (%s split)\n%s", o.model.c_str(), o.data_dir.c_str(), o.split.c_str(), table.c_str());
  }
  return 0;
}

void AddTrainPerceptionCommand(CLI::App& app, int* exit_status) {
  auto tp = std::make_shared<TrainPerceptionOptions>();
  auto* tpc =
      app.add_subcommand("train-perception", "train a predictor (bev, route, stop) on a driving dataset (resumable)");
  tpc->add_option("--model", tp->model, "bev | route | stop")->required();
  tpc->add_option("--config", tp->config_file,
                  "YAML with model: and train: (default experiments/configs/perception_<model>.yaml)")
      ->check(CLI::ExistingFile);
  tpc->add_option("--data", tp->data_dir, "dataset folder (sumodrive collect)")->required();
  tpc->add_option("--out", tp->out_dir, "run folder (last.pt, best.pt, train_log.csv, eval_log.csv)")->required();
  tpc->add_flag("--resume", tp->resume, "continue the run in --out from its last.pt");
  tpc->add_option("--time-budget", tp->time_budget_s, "total seconds of training (overrides train.time_budget_s)");
  tpc->add_flag("--quiet", tp->quiet, "no progress lines");
  tpc->callback([tp, exit_status] { *exit_status = RunTrainPerception(*tp); });
}

void AddEvalPerceptionCommand(CLI::App& app, int* exit_status) {
  auto ep = std::make_shared<EvalPerceptionOptions>();
  auto* epc = app.add_subcommand("eval-perception",
                                 "offline metrics of a predictor on a dataset split (IoU, F1/AUC, pose RMSE)");
  epc->add_option("--model", ep->model, "bev | route | stop | localization")->required();
  epc->add_option("--ckpt", ep->ckpt, "checkpoint (.pt); not used by localization");
  epc->add_option("--config", ep->config_file, "localization: YAML with a localization: section")
      ->check(CLI::ExistingFile);
  epc->add_option("--data", ep->data_dir, "dataset folder")->required();
  epc->add_option("--split", ep->split, "val | train | all")->default_val("val");
  epc->add_option("--max-frames", ep->max_frames, "evaluate this many frames, evenly spread (0 = all)")
      ->default_val(0)
      ->check(CLI::Range(0, 100'000'000));
  epc->add_option("--batch-size", ep->batch_size, "frames per batch")->default_val(16)->check(CLI::PositiveNumber);
  epc->add_option("--threads", ep->threads, "LibTorch threads")->default_val(2)->check(CLI::PositiveNumber);
  epc->add_flag("--json", ep->json, "print one JSON object");
  epc->callback([ep, exit_status] { *exit_status = RunEvalPerception(*ep); });
}

namespace {
// The flags of `export-perception`: the checkpoint read, the file written, float16 or not.
struct ExportPerceptionFlags {
  std::string in, out;
  bool half = false;
};
}  // namespace

void AddExportPerceptionCommand(CLI::App& app, int* exit_status) {
  auto flags = std::make_shared<ExportPerceptionFlags>();
  auto* pex = app.add_subcommand("export-perception",
                                 "copy a perception checkpoint without optimiser state (optionally float16)");
  pex->add_option("--ckpt", flags->in, "checkpoint (best.pt or last.pt)")->required()->check(CLI::ExistingFile);
  pex->add_option("--out", flags->out, "output .pt")->required();
  pex->add_flag("--half", flags->half, "store weights in float16");
  pex->callback([flags, exit_status] {
    ExportPerceptionModel(flags->in, flags->out, flags->half);
    *exit_status = 0;
  });
}

}  // namespace sd
