// The sumodrive program: `batch`, `bench`, `render-bev`, `render-cams`, `train` (and its internal
// `ppo-worker`), `export-policy`, `collect`, `dataset-info`, `train-perception`,
// `eval-perception`, `export-perception`. Configuration and input errors
// print one message naming the file and key and exit with status 2; a missed `expect:`
// bound in `batch` exits 1.
#include <CLI/CLI.hpp>
#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>
#include <sstream>

#include "core/config_error.hpp"
#include "experiments/batch_runner.hpp"
#include "experiments/bench_runner.hpp"
#include "experiments/collect_command.hpp"
#include "experiments/dataset_info_command.hpp"
#include "experiments/perception_commands.hpp"
#include "experiments/render_bev.hpp"
#include "experiments/render_cams.hpp"
#include "experiments/train_command.hpp"
#include "perception/dataset/dataset_error.hpp"
#include "perception/perception_checkpoint.hpp"

namespace {

std::vector<int> ParseSeeds(const std::string& s) {
  std::vector<int> seeds;
  std::stringstream ss(s);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    try {
      std::size_t used = 0;
      seeds.push_back(std::stoi(tok, &used));
      if (used != tok.size()) throw std::invalid_argument(tok);
    } catch (const std::exception&) {
      throw sd::ConfigError("", "--seeds", "expected comma-separated integers, got '" + s + "'", "e.g. --seeds 0,1,2");
    }
  }
  return seeds;
}

}  // namespace

int main(int argc, char** argv) {
  // LibTorch allocates and frees tensors of tens of MB per minibatch; glibc's default serves
  // those by mmap/munmap, and the page faults cost 10x the compute on this VM (measured:
  // 2.4 s vs 0.24 s per 256-sample PPO step). Keep large blocks in the heap instead.
  mallopt(M_MMAP_THRESHOLD, 512 << 20);
  mallopt(M_TRIM_THRESHOLD, 1024 << 20);
  // Training runs LibTorch's OpenMP threads next to env worker processes on few cores: with
  // libgomp's default active waiting, a preempted thread makes the other spin (measured 10x
  // slower updates on 2 busy cores). libgomp reads OMP_WAIT_POLICY when it loads, so set it
  // and restart the program once.
  // The same holds for the perception commands on a shared machine (measured: 2 threads 4-6x
  // slower than 1 with active waiting while other work ran).
  const std::string cmd = argc > 1 ? argv[1] : "";
  if ((cmd == "train" || cmd == "train-perception" || cmd == "eval-perception") && !std::getenv("OMP_WAIT_POLICY")) {
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    execv("/proc/self/exe", argv);  // returns only on failure: then go on as we are
  }
  CLI::App app{"sumodrive: sensorimotor RL for urban driving on SUMO"};
  app.require_subcommand(1);

  sd::BatchOptions batch;
  std::string seeds;
  auto* b = app.add_subcommand("batch", "evaluate an agent on every route x seed of a config (leaderboard scoring)");
  b->add_option("--config", batch.config_file, "experiment YAML")->required()->check(CLI::ExistingFile);
  b->add_option("--out", batch.out_dir, "output folder (default runs/<config name>)");
  b->add_option("--seeds", seeds, "comma-separated seeds (default: the config's)");
  b->add_option("--agent", batch.agent, "autopilot | ppo:CHECKPOINT")->default_val("autopilot");
  b->add_flag("--resume", batch.resume, "skip episodes already in OUT/summary.json");
  b->add_flag("--quiet", batch.quiet, "no per-episode progress");

  sd::BenchOptions bench;
  auto* be = app.add_subcommand("bench", "steps per second of each stage, as JSON");
  be->add_option("--config", bench.config_file, "experiment YAML")->required()->check(CLI::ExistingFile);
  be->add_option("--steps", bench.steps, "steps per stage")->default_val(2000)->check(CLI::PositiveNumber);
  be->add_flag("--json", bench.json, "print one JSON object");

  sd::RenderBevOptions render;
  auto* rb = app.add_subcommand("render-bev", "PNG frames and a video of one episode's colour BEV");
  rb->add_option("--config", render.config_file, "experiment YAML")->required()->check(CLI::ExistingFile);
  rb->add_option("--out", render.out_dir, "output folder")->required();
  rb->add_option("--seed", render.seed, "episode seed")->default_val(0);
  rb->add_option("--route", render.route, "route index in the config")->default_val(0);
  rb->add_option("--max-frames", render.max_frames, "frame limit")->default_val(3000);

  rb->add_option("--agent", render.agent, "autopilot | ppo:CHECKPOINT")->default_val("autopilot");

  sd::TrainOptions train;
  auto* tr = app.add_subcommand("train", "train ROACH's PPO expert (checkpoints, CSV logs, resumable)");
  tr->add_option("--config", train.config_file, "experiment YAML with a ppo: section")->required()->check(CLI::ExistingFile);
  tr->add_option("--out", train.out_dir, "run folder (last.pt, best.pt, train_log.csv, eval_log.csv)")->required();
  tr->add_flag("--resume", train.resume, "continue the run in --out from its last.pt");
  tr->add_option("--updates", train.updates, "stop after this many updates in total (default: ppo.total_steps)");
  tr->add_option("--time-budget", train.time_budget, "seconds of training in this invocation (default: ppo.time_budget)");
  tr->add_flag("--quiet", train.quiet, "no progress lines");

  std::string export_in, export_out;
  auto* ex = app.add_subcommand("export-policy", "copy a PPO checkpoint without its optimiser state (a few MB)");
  ex->add_option("--ckpt", export_in, "checkpoint (last.pt or best.pt)")->required()->check(CLI::ExistingFile);
  ex->add_option("--out", export_out, "output .pt")->required();

  sd::WorkerOptions worker;
  auto* wk = app.add_subcommand("ppo-worker", "");  // internal: an env worker of `train` (empty help hides it)
  wk->add_option("--config", worker.config_file)->required();
  wk->add_option("--control-fd", worker.control_fd)->required();
  wk->add_option("--shm-fd", worker.shm_fd)->required();
  wk->add_option("--slot", worker.slot);

  sd::RenderCamsOptions cams;
  auto* rc = app.add_subcommand("render-cams", "PNG frames and a video of one episode through the cameras, with the BEV");
  rc->add_option("--config", cams.config_file, "experiment YAML")->required()->check(CLI::ExistingFile);
  rc->add_option("--out", cams.out_dir, "output folder")->required();
  rc->add_option("--seed", cams.seed, "episode seed")->default_val(0);
  rc->add_option("--route", cams.route, "route index in the config")->default_val(0);
  rc->add_option("--max-frames", cams.max_frames, "frame limit")->default_val(3000);
  rc->add_option("--weather", cams.weather, "weather preset (ClearNoon, HardRainNoon, ClearNight, ...) or dynamic");
  rc->add_option("--detail", cams.detail, "low | medium | high (default: the config's)");

  sd::CollectCommandOptions collect;
  auto* co = app.add_subcommand("collect", "driving dataset: the perturbed autopilot over the config's towns (HDF5, resumable)");
  co->add_option("--config", collect.config_file, "collect YAML (default experiments/configs/collect.yaml)")
      ->check(CLI::ExistingFile);
  co->add_option("--out", collect.out_dir, "dataset folder (episode_*.h5, index.json)")->required();
  auto* co_frames = co->add_option("--frames", collect.frames, "dataset size in frames (10 Hz)")->check(CLI::PositiveNumber);
  co->add_option("--hours", collect.hours, "dataset size in hours of driving")->check(CLI::PositiveNumber)->excludes(co_frames);
  co->add_option("--seed", collect.seed, "collection seed (default: collect.seed of the config)")->check(CLI::NonNegativeNumber);
  co->add_flag("--resume", collect.resume, "continue the dataset in --out after an interruption");
  co->add_flag("--quiet", collect.quiet, "no progress lines");

  sd::DatasetInfoOptions info;
  auto* di = app.add_subcommand("dataset-info", "counts, class balance and a sample sheet PNG of a driving dataset");
  di->add_option("dir", info.dir, "dataset folder")->required();
  di->add_option("--sheet", info.sheet, "sample sheet PNG (default DIR/sample_sheet.png)");
  di->add_option("--samples", info.samples, "frames on the sample sheet")->default_val(6)->check(CLI::PositiveNumber);
  di->add_option("--pixel-frames", info.pixel_frames, "frames sampled for the pixel balance (0 = all)")
      ->default_val(2000)->check(CLI::NonNegativeNumber);
  di->add_option("--seed", info.seed, "seed of the sampled frames")->default_val(0);
  di->add_flag("--json", info.json, "print one JSON object");
  di->add_flag("--verify", info.verify, "read every frame in full (all checksums) and count unreadable ones");

  sd::TrainPerceptionOptions tp;
  auto* tpc = app.add_subcommand("train-perception", "train a predictor (bev, route, stop) on a driving dataset (resumable)");
  tpc->add_option("--model", tp.model, "bev | route | stop")->required();
  tpc->add_option("--config", tp.config_file, "YAML with model: and train: (default experiments/configs/perception_<model>.yaml)")
      ->check(CLI::ExistingFile);
  tpc->add_option("--data", tp.data_dir, "dataset folder (sumodrive collect)")->required();
  tpc->add_option("--out", tp.out_dir, "run folder (last.pt, best.pt, train_log.csv, eval_log.csv)")->required();
  tpc->add_flag("--resume", tp.resume, "continue the run in --out from its last.pt");
  tpc->add_option("--time-budget", tp.time_budget_s, "total seconds of training (overrides train.time_budget_s)");
  tpc->add_flag("--quiet", tp.quiet, "no progress lines");

  sd::EvalPerceptionOptions ep;
  auto* epc = app.add_subcommand("eval-perception", "offline metrics of a predictor on a dataset split (IoU, F1/AUC, pose RMSE)");
  epc->add_option("--model", ep.model, "bev | route | stop | localization")->required();
  epc->add_option("--ckpt", ep.ckpt, "checkpoint (.pt); not used by localization");
  epc->add_option("--config", ep.config_file, "localization: YAML with a localization: section")->check(CLI::ExistingFile);
  epc->add_option("--data", ep.data_dir, "dataset folder")->required();
  epc->add_option("--split", ep.split, "val | train | all")->default_val("val");
  epc->add_option("--max-frames", ep.max_frames, "evaluate this many frames, evenly spread (0 = all)")->default_val(0);
  epc->add_option("--batch-size", ep.batch_size, "frames per batch")->default_val(16)->check(CLI::PositiveNumber);
  epc->add_option("--threads", ep.threads, "LibTorch threads")->default_val(2)->check(CLI::PositiveNumber);
  epc->add_flag("--json", ep.json, "print one JSON object");

  std::string pexport_in, pexport_out;
  bool pexport_half = false;
  auto* pex = app.add_subcommand("export-perception", "copy a perception checkpoint without optimiser state (optionally float16)");
  pex->add_option("--ckpt", pexport_in, "checkpoint (best.pt or last.pt)")->required()->check(CLI::ExistingFile);
  pex->add_option("--out", pexport_out, "output .pt")->required();
  pex->add_flag("--half", pexport_half, "store weights in float16");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    if (*b) {
      if (!seeds.empty()) batch.seeds = ParseSeeds(seeds);
      return sd::RunBatch(batch);
    }
    if (*be) return sd::RunBench(bench);
    if (*rb) return sd::RunRenderBev(render);
    if (*rc) return sd::RunRenderCams(cams);
    if (*tr) return sd::RunTrain(train);
    if (*wk) return sd::RunPpoWorker(worker);
    if (*ex) return sd::RunExportPolicy(export_in, export_out);
    if (*co) return sd::RunCollect(collect);
    if (*di) return sd::RunDatasetInfo(info);
    if (*tpc) return sd::RunTrainPerception(tp);
    if (*epc) return sd::RunEvalPerception(ep);
    if (*pex) {
      sd::ExportPerceptionModel(pexport_in, pexport_out, pexport_half);
      return 0;
    }
  } catch (const sd::ConfigError& e) {
    std::fprintf(stderr, "sumodrive: error: %s\n", e.what());
    return 2;
  } catch (const sd::DatasetError& e) {
    std::fprintf(stderr, "sumodrive: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sumodrive: error: %s\n", e.what());
    return 3;
  }
  return 0;
}
