#include "experiments/batch_command.hpp"

#include <CLI/CLI.hpp>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/config_error.hpp"
#include "experiments/batch_runner.hpp"
#include "experiments/batch_worker.hpp"
#include "experiments/experiment_config.hpp"

namespace sd {
namespace {

// The flags of `batch`: the options, with --seeds as given ("" = the config's seeds).
struct BatchFlags {
  BatchOptions options;
  std::string seeds;
};

// "0,1,2" as integers; ConfigError naming --seeds on anything else.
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
      throw ConfigError("", "--seeds", "expected comma-separated integers, got '" + s + "'", "e.g. --seeds 0,1,2");
    }
  }
  CheckSeeds("", "--seeds", seeds);
  return seeds;
}

int RunBatchCommand(BatchFlags& flags) {
  if (!flags.seeds.empty()) flags.options.seeds = ParseSeeds(flags.seeds);
  return RunBatch(flags.options);
}

}  // namespace

void AddBatchCommand(CLI::App& app, int* exit_status) {
  auto flags = std::make_shared<BatchFlags>();
  BatchOptions& batch = flags->options;
  auto* b = app.add_subcommand("batch", "evaluate an agent on every route x seed of a config (leaderboard scoring)");
  b->add_option("--config", batch.config_file, "experiment YAML")->required()->check(CLI::ExistingFile);
  b->add_option("--out", batch.out_dir, "output folder (default runs/<config name>)");
  b->add_option("--seeds", flags->seeds, "comma-separated seeds (default: the config's)");
  b->add_option("--agent", batch.agent, "autopilot | ppo:CHECKPOINT")->default_val("autopilot");
  b->add_flag("--resume", batch.resume, "skip the episodes already recorded in OUT (episodes.jsonl)");
  b->add_flag("--quiet", batch.quiet, "no per-episode progress");
  b->add_option("--junit", batch.junit,
                "also write a JUnit XML report here (a test case per episode; expect: misses are failures)");
  b->add_option("--max-episodes", batch.max_episodes, "refuse runs of more routes x seeds than this")
      ->default_val(10000)
      ->check(CLI::Range(1, 100000000));
  b->callback([flags, exit_status] { *exit_status = RunBatchCommand(*flags); });

  auto worker = std::make_shared<BatchWorkerOptions>();
  auto* w = app.add_subcommand("batch-worker", "batch's episode process (internal)");
  w->group("");  // hidden from --help
  w->add_option("--config", worker->config_file)->required();
  w->add_option("--agent", worker->agent)->required();
  w->add_option("--fingerprint", worker->fingerprint)->required();
  w->add_option("--result-fd", worker->result_fd)->required();
  w->callback([worker, exit_status] { *exit_status = RunBatchWorker(*worker); });
}

}  // namespace sd
