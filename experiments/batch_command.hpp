// The `batch` subcommand of the sumodrive program: its flags (--config, --out, --seeds,
// --agent, --resume, --quiet), and RunBatch (experiments/batch_runner.hpp) once they are parsed.
#pragma once

namespace CLI {
class App;
}  // namespace CLI

namespace sd {

// Adds `batch` to `app`. When the command line names it, it runs after parsing and stores its
// exit status (0, or 1 for a missed `expect:` bound) in *exit_status; a bad --seeds list throws
// ConfigError.
void AddBatchCommand(CLI::App& app, int* exit_status);

}  // namespace sd
