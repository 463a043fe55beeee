// The `batch` subcommand of the sumodrive program: its flags (--config, --out, --seeds,
// --agent, --resume, --quiet, --max-episodes), and RunBatch (experiments/batch_runner.hpp) once
// they are parsed; and the internal `batch-worker` that runs batch's episodes
// (experiments/batch_worker.hpp).
#pragma once

namespace CLI {
class App;
}  // namespace CLI

namespace sd {

// Adds `batch` and the hidden `batch-worker` to `app`. When the command line names it, it runs after parsing and stores
// its exit status (0, 1 for a missed `expect:` bound, 130 / 143 when stopped by SIGINT / SIGTERM) in *exit_status; a
// bad --seeds list throws ConfigError.
void AddBatchCommand(CLI::App& app, int* exit_status);

}  // namespace sd
