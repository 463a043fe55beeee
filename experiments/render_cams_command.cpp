#include "experiments/render_cams_command.hpp"

#include <CLI/CLI.hpp>
#include <memory>

#include "experiments/render_cams.hpp"

namespace sd {

void AddRenderCamsCommand(CLI::App& app, int* exit_status) {
  auto cams = std::make_shared<RenderCamsOptions>();
  auto* rc =
      app.add_subcommand("render-cams", "PNG frames and a video of one episode through the cameras, with the BEV");
  rc->add_option("--config", cams->config_file, "experiment YAML")->required()->check(CLI::ExistingFile);
  rc->add_option("--out", cams->out_dir, "output folder")->required();
  rc->add_option("--seed", cams->seed, "episode seed")->default_val(0);
  rc->add_option("--route", cams->route, "route index in the config")->default_val(0);
  rc->add_option("--max-frames", cams->max_frames, "frame limit")->default_val(3000);
  rc->add_option("--weather", cams->weather, "weather preset (ClearNoon, HardRainNoon, ClearNight, ...) or dynamic");
  rc->add_option("--detail", cams->detail, "low | medium | high (default: the config's)");
  rc->callback([cams, exit_status] { *exit_status = RunRenderCams(*cams); });
}

}  // namespace sd
