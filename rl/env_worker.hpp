// Env workers: one DrivingEnv per process (libsumo allows one simulation per process),
// driven by the learner through a socket (one command byte each way) and a shared-memory
// slot that holds the command's arguments, the step's results and the observation buffers.
//
// Protocol: the worker maps the slot, builds its env, writes the observation shape and
// answers 'H'. Then per command byte from the learner: 'R' reset (seed, route, traffic in the
// slot), 'S' step (action in the slot), 'Q' quit; the worker answers 'K' when the slot holds
// the new observation (with `want_expert`, also the autopilot's action for the new state, for
// the imitation loss), or 'E' with a message in the slot.
// Batched predictors (rl/batched_predictors.hpp): when the learner sets predictor_bytes, the
// worker's predicted sources do not run their models: mid-command, the worker writes their
// inputs to the slot's predictor area, sets want_* and answers 'P'; the learner runs the
// requests of all workers as one batch, writes the outputs there and answers 'G'; the
// command then goes on (a tick asks at most twice: camera models, then the route model).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/route.hpp"
#include "rl/driving_env.hpp"

namespace sd {

constexpr int kMaxWorkerMeasurements = 16;
constexpr int kMaxWorkerEvents = 16;

// One of a step's events (core/infraction.hpp's Event) as the slot carries it.
struct WorkerEvent {
  std::int32_t type = 0;         // EventType
  std::int32_t actor = -1;       // actor uid, -1 none
  std::int32_t on_crossing = 0;  // 1: the ego's footprint overlapped a pedestrian crossing
  double t = 0;                  // s since the episode's start
  double x = 0, y = 0;           // m, map frame, the ego's position
  double value = 0;              // event-specific (e.g. m driven outside lanes)
  double ego_speed = 0;          // m/s
};

struct WorkerSlot {
  // learner -> worker
  std::uint64_t seed = 0;
  std::int32_t route = 0;
  std::int32_t vehicles = 0, pedestrians = 0;
  float action[2] = {0, 0};
  float start_offset = -1;            // m into the route (< 0: the env's default)
  std::int32_t want_expert = 0;       // 1: also answer the autopilot's action for each new state
  std::uint64_t predictor_bytes = 0;  // bytes of the predictor area (0: the worker runs its own models)
  // worker -> learner with 'P' (predictor request), outputs learner -> worker with 'G'
  std::int32_t want_bev = 0, want_stop = 0, want_route = 0;
  float stop_p = 0;              // output: the stop model's probability
  float route_targets[10] = {};  // 5 x (x fwd, y left), m, ego frame
  // worker -> learner
  std::int32_t channels = 0, height = 0, width = 0, measurements = 0;
  float reward = 0;
  std::int32_t terminated = 0, truncated = 0, end = 0;
  float route_completion = 0;
  std::int64_t tick = 0;
  float obs_measurements[kMaxWorkerMeasurements] = {};
  float expert_action[2] = {0, 0};  // the autopilot's (acc, steer) in [-1, 1] for this state
  char message[512] = {};
  // worker -> learner: the rest of the step's info (read by the Python vector env)
  std::int32_t affected_by_red_light = 0;
  std::int32_t num_events = 0;  // this step's events; the first kMaxWorkerEvents are in `events`
  WorkerEvent events[kMaxWorkerEvents];
  float driving_score = 0, infraction_score = 0;  // the episode's (leaderboard formula) at its end, else 0
  // learner -> worker: bytes of the camera area at WorkerCameraOffset (0: the images are not copied)
  std::uint64_t camera_bytes = 0;
  // followed by the BEV: channels x height x width uint8 at offset sizeof(WorkerSlot) rounded to
  // 64, then (predictor_bytes > 0) the predictor area at WorkerPredictorOffset, then
  // (camera_bytes > 0) the cameras' RGB8 images (cameras x h x w x 3) at WorkerCameraOffset
};

// Bytes of a slot for a BEV of this size (without a predictor area).
std::size_t WorkerSlotBytes(int channels, int height, int width);
std::size_t WorkerBevOffset();
// Where the predictor area starts (64-aligned, after the BEV).
std::size_t WorkerPredictorOffset(int channels, int height, int width);
// Where the camera area starts (64-aligned, after the BEV and the predictor area).
std::size_t WorkerCameraOffset(int channels, int height, int width, std::size_t predictor_bytes);

// The predictor area: offsets of its parts (bytes from the area's start) and its size.
struct PredictorArea {
  std::size_t images = 0;                     // the rig's RGB8 images, packed (cameras x h x w x 3)
  std::size_t bev = 0;                        // output: classes x plane (255 / 0)
  std::size_t road = 0, lane = 0, route = 0;  // the route model's inputs and output, one plane each
  std::size_t bytes = 0;
};
PredictorArea MakePredictorArea(std::size_t image_bytes, std::size_t bev_bytes, std::size_t plane_bytes);

// Serves the learner until 'Q' or until the control socket closes. Returns the exit status.
// `plan_routes` gives the training routes, planned with the env's own traffic simulator.
int RunEnvWorker(const EnvConfig& env_config, const std::function<std::vector<Route>(TrafficSim&)>& plan_routes,
                 int control_fd, int shm_fd);

}  // namespace sd
