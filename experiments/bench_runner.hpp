// `sumodrive bench`: steps per second of each stage on one config, in one process:
//   privileged_env: DrivingEnv::Step with the BEV observation (autopilot driving; the
//                   autopilot's own time is excluded and reported as autopilot_act)
//   traffic_only:   SUMO alone (SetEgo + Step + Read)
//   bev_render:     the 15-plane BEV from a recorded tick
//   camera_env:     privileged_env plus the camera rig (default: three 320 x 160) every tick
//   camera_render:  the camera rig alone (also reported as ms per camera, with the resident
//                   scene's triangle count and its chunks resident and built; runs with
//                   camera_env)
//   learner:        PPO minibatch samples per second (experiments/bench_learner.hpp), with the
//                   config's BEV size, ppo.batch_size and ppo.threads; also learner_act, the
//                   rollout's batched action draws (env steps/s at batch ppo.n_envs)
// --stages picks them (default: every stage but learner). Prints one JSON object; also the peak
// RSS, core count and, with privileged_env, the actor counts and the network size.
#pragma once

#include <string>
#include <vector>

namespace sd {

struct BenchOptions {
  std::string config_file;
  int steps = 2000;
  bool json = false;
  // Stage names (kBenchStages); empty = kDefaultBenchStages.
  std::vector<std::string> stages;
  int minibatches = 20;  // learner: timed minibatch updates
};

inline const std::vector<std::string> kBenchStages = {"privileged_env", "bev_render", "camera_env", "traffic_only",
                                                      "learner"};
inline const std::vector<std::string> kDefaultBenchStages = {"privileged_env", "bev_render", "camera_env",
                                                             "traffic_only"};

int RunBench(const BenchOptions& options);

}  // namespace sd
