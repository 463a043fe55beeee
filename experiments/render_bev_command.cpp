#include "experiments/render_bev_command.hpp"

#include <CLI/CLI.hpp>
#include <memory>

#include "experiments/render_bev.hpp"

namespace sd {

void AddRenderBevCommand(CLI::App& app, int* exit_status) {
  auto render = std::make_shared<RenderBevOptions>();
  auto* rb = app.add_subcommand("render-bev", "PNG frames and a video of one episode's colour BEV");
  rb->add_option("--config", render->config_file, "experiment YAML")->required()->check(CLI::ExistingFile);
  rb->add_option("--out", render->out_dir, "output folder")->required();
  rb->add_option("--seed", render->seed, "episode seed")->default_val(0);
  rb->add_option("--route", render->route, "route index in the config")->default_val(0)->check(CLI::Range(0, 100000));
  rb->add_option("--max-frames", render->max_frames, "frame limit (1 or more)")
      ->default_val(3000)
      ->check(CLI::Range(1, 10'000'000));
  rb->add_option("--agent", render->agent, "autopilot | ppo:CHECKPOINT")->default_val("autopilot");
  rb->callback([render, exit_status] { *exit_status = RunRenderBev(*render); });
}

}  // namespace sd
