// `sumodrive bench`: steps per second of each stage on one config, in one process:
//   privileged_env: DrivingEnv::Step with the BEV observation (autopilot driving; the
//                   autopilot's own time is excluded and reported as autopilot_act)
//   traffic_only:   SUMO alone (SetEgo + Step + Read)
//   bev_render:     the 15-plane BEV from a recorded tick
//   camera_env:     privileged_env plus the camera rig (default: three 320 x 160) every tick
//   camera_render:  the camera rig alone (also reported as ms per camera, with the scene's
//                   triangle count)
// Prints one JSON object; also the peak RSS, core count, actor counts and the network size.
#pragma once

#include <string>

namespace sd {

struct BenchOptions {
  std::string config_file;
  int steps = 2000;
  bool json = false;
};

int RunBench(const BenchOptions& options);

}  // namespace sd
