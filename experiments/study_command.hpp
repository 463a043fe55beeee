// The `study` subcommand of the sumodrive program: its flags (--config, --out, --resume,
// --only, --jobs) and RunStudy (experiments/study_runner.hpp) once they are parsed.
#pragma once

namespace CLI {
class App;
}  // namespace CLI

namespace sd {

// Adds `study` to `app`; when the command line names it, it runs after parsing and stores its
// exit status (0, 1 a cell missed an `expect:` bound, 3 a cell failed, 130/143 on a signal)
// in *exit_status. A bad study file or folder throws ConfigError.
void AddStudyCommand(CLI::App& app, int* exit_status);

}  // namespace sd
