// The `render-cams` subcommand of the sumodrive program: its flags (--config, --out, --seed,
// --route, --max-frames, --weather, --detail), and RunRenderCams (experiments/render_cams.hpp)
// once they are parsed.
#pragma once

namespace CLI {
class App;
}  // namespace CLI

namespace sd {

// Adds `render-cams` to `app`. When the command line names it, it runs after parsing and stores
// its exit status in *exit_status.
void AddRenderCamsCommand(CLI::App& app, int* exit_status);

}  // namespace sd
