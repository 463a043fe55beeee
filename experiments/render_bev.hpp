// `sumodrive render-bev`: one autopilot episode's colour BEV as PNG frames and a video.
#pragma once

#include <string>

namespace sd {

struct RenderBevOptions {
  std::string config_file, out_dir;
  int seed = 0;
  int route = 0;  // index into the config's routes
  int max_frames = 3000;
  int scale = 3;                    // upscaling of the 192 x 192 picture
  std::string agent = "autopilot";  // autopilot | ppo:CHECKPOINT
};

int RunRenderBev(const RenderBevOptions& options);

}  // namespace sd
