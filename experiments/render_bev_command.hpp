// The `render-bev` subcommand of the sumodrive program: its flags (--config, --out, --seed,
// --route, --max-frames, --agent), and RunRenderBev (experiments/render_bev.hpp) once they are
// parsed.
#pragma once

namespace CLI {
class App;
}  // namespace CLI

namespace sd {

// Adds `render-bev` to `app`. When the command line names it, it runs after parsing and stores
// its exit status in *exit_status.
void AddRenderBevCommand(CLI::App& app, int* exit_status);

}  // namespace sd
