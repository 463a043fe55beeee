// Env workers: one DrivingEnv per process (libsumo allows one simulation per process),
// driven by the learner through a socket (one command byte each way) and a shared-memory
// slot that holds the command's arguments, the step's results and the observation buffers.
//
// Protocol: the worker maps the slot, builds its env, writes the observation shape and
// answers 'H'. Then per command byte from the learner: 'R' reset (seed, route, traffic in the
// slot), 'S' step (action in the slot), 'Q' quit; the worker answers 'K' when the slot holds
// the new observation (with `want_expert`, also the autopilot's action for the new state, for
// the imitation loss), or 'E' with a message in the slot.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/route.hpp"
#include "rl/driving_env.hpp"

namespace sd {

constexpr int kMaxWorkerMeasurements = 16;

struct WorkerSlot {
  // learner -> worker
  std::uint64_t seed = 0;
  std::int32_t route = 0;
  std::int32_t vehicles = 0, pedestrians = 0;
  float action[2] = {0, 0};
  float start_offset = -1;       // m into the route (< 0: the env's default)
  std::int32_t want_expert = 0;  // 1: also answer the autopilot's action for each new state
  // worker -> learner
  std::int32_t channels = 0, height = 0, width = 0, measurements = 0;
  float reward = 0;
  std::int32_t terminated = 0, truncated = 0, end = 0;
  float route_completion = 0;
  std::int64_t tick = 0;
  float obs_measurements[kMaxWorkerMeasurements] = {};
  float expert_action[2] = {0, 0};  // the autopilot's (acc, steer) in [-1, 1] for this state
  char message[512] = {};
  // followed by the BEV: channels x height x width uint8 at offset sizeof(WorkerSlot) rounded to 64
};

// Bytes of a slot for a BEV of this size.
std::size_t WorkerSlotBytes(int channels, int height, int width);
std::size_t WorkerBevOffset();

// Serves the learner until 'Q' or until the control socket closes. Returns the exit status.
// `plan_routes` gives the training routes, planned with the env's own traffic simulator.
int RunEnvWorker(const EnvConfig& env_config, const std::function<std::vector<Route>(TrafficSim&)>& plan_routes,
                 int control_fd, int shm_fd);

}  // namespace sd
