// `sumodrive render-cams`: one autopilot episode seen through the camera rig, as PNG frames
// and a video: the cameras side by side (ordered left to right by yaw) next to the colour BEV.
#pragma once

#include <string>

namespace sd {

struct RenderCamsOptions {
  std::string config_file, out_dir;
  int seed = 0;
  int route = 0;  // index into the config's routes
  int max_frames = 3000;
  std::string weather;  // preset name overriding the config's ("" = config), or "dynamic"
  std::string detail;   // low | medium | high overriding the config's ("" = config)
  int scale = 2;        // upscaling of the camera images
};

int RunRenderCams(const RenderCamsOptions& options);

}  // namespace sd
