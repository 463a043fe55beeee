// The `bench` subcommand of the sumodrive program: its flags (--config, --steps, --json, --stages,
// --minibatches), and
// RunBench (experiments/bench_runner.hpp) once they are parsed.
#pragma once

namespace CLI {
class App;
}  // namespace CLI

namespace sd {

// Adds `bench` to `app`. When the command line names it, it runs after parsing and stores its
// exit status in *exit_status.
void AddBenchCommand(CLI::App& app, int* exit_status);

}  // namespace sd
