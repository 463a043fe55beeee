#include "experiments/bench_command.hpp"

#include <CLI/CLI.hpp>
#include <memory>

#include "experiments/bench_runner.hpp"

namespace sd {

void AddBenchCommand(CLI::App& app, int* exit_status) {
  auto bench = std::make_shared<BenchOptions>();
  auto* be = app.add_subcommand("bench", "steps per second of each stage, as JSON");
  be->add_option("--config", bench->config_file, "experiment YAML")->required()->check(CLI::ExistingFile);
  be->add_option("--steps", bench->steps, "steps per stage")->default_val(2000)->check(CLI::PositiveNumber);
  be->add_flag("--json", bench->json, "print one JSON object");
  be->add_option("--stages", bench->stages,
                 "comma-separated stages: privileged_env, bev_render, camera_env, traffic_only, learner "
                 "(default: all but learner)")
      ->delimiter(',');
  be->add_option("--minibatches", bench->minibatches, "learner: timed minibatch updates")
      ->default_val(20)
      ->check(CLI::PositiveNumber);
  be->callback([bench, exit_status] { *exit_status = RunBench(*bench); });
}

}  // namespace sd
