// VecEnv: N env worker processes (see env_worker.hpp) stepped in lock-step by the learner.
// Each worker is a fresh process (fork + exec of `worker_argv`, plus "--control-fd 3
// --shm-fd 4"); its observation lives in a shared-memory slot the learner reads in place. A
// worker that dies or stops answering within `timeout` seconds is killed and restarted; the
// call reports it so the learner can drop that worker's episode. With a PredictorServer, the
// workers' learned predictors run here, batched over the workers' requests of each tick
// (rl/predictor_server.hpp); without one, each worker runs its own at batch 1.
#pragma once

#include <sys/types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rl/env_worker.hpp"
#include "rl/predictor_server.hpp"

namespace sd {

struct EpisodeSpec {
  std::uint64_t seed = 0;
  int route = 0;
  int vehicles = 0, pedestrians = 0;
  double start_offset = -1;  // m into the route (< 0: the env's default)
};

struct ObservationShape {
  int channels = 15, height = 192, width = 192, measurements = 6;
  std::size_t camera_bytes = 0;  // RGB8 bytes of the cameras each worker copies to its slot (0: none)
};

class VecEnv {
 public:
  VecEnv(std::vector<std::string> worker_argv, int n, ObservationShape shape, double timeout = 120.0,
         std::shared_ptr<PredictorServer> predictors = nullptr);
  ~VecEnv();
  VecEnv(const VecEnv&) = delete;
  VecEnv& operator=(const VecEnv&) = delete;

  int size() const { return static_cast<int>(workers_.size()); }
  // Resets the listed envs (in parallel). Returns, per listed env, whether its worker was
  // restarted on the way (the reset is then retried on the fresh worker).
  std::vector<bool> Reset(const std::vector<int>& envs, const std::vector<EpisodeSpec>& specs);
  // Steps every env with its action (acc, steer in [-1, 1]). Returns per env true when its
  // worker died during the step and was restarted (its slot then holds no valid result).
  std::vector<bool> Step(const std::vector<std::array<float, 2>>& actions);
  // Starts a step of the listed envs (actions[k] for envs[k]) and returns at once, so that the
  // learner can work while they step; FinishStep waits for them. Other envs may be stepped or
  // reset in between; the listed ones must not be until FinishStep.
  void BeginStep(const std::vector<int>& envs, const std::vector<std::array<float, 2>>& actions);
  // Waits for the step BeginStep started for `envs`. Returns per listed env true when its
  // worker died during the step and was restarted (its slot then holds no valid result).
  std::vector<bool> FinishStep(const std::vector<int>& envs);
  // Steps every env but those in `reset_envs`, which are reset with `specs` in the same
  // exchange (their actions are ignored), so the resets overlap the other envs' steps. Returns
  // per env true when its worker died and was restarted (no valid result; not reset).
  std::vector<bool> StepOrReset(const std::vector<std::array<float, 2>>& actions, const std::vector<int>& reset_envs,
                                const std::vector<EpisodeSpec>& specs);

  // With `on`, every reset and step also returns the autopilot's action for the new state
  // (WorkerSlot::expert_action); applied from the next Reset on.
  void RequestExpertActions(bool on) { expert_ = on; }

  const WorkerSlot& slot(int i) const { return *workers_[i].slot; }
  const std::uint8_t* bev(int i) const { return workers_[i].bev; }
  pid_t pid(int i) const { return workers_[i].pid; }
  // The memfd of worker i's slot (WorkerSlotBytes of the shape): other mappings of it, e.g.
  // the Python package's batched views, see the same memory. Changes when the worker restarts.
  int shm_fd(int i) const { return workers_[i].shm; }
  // Bytes of worker i's slot (the memfd's size).
  std::size_t slot_bytes(int i) const { return workers_[i].bytes; }
  int restarts() const { return restarts_; }
  // CPU time (user + system) the live workers have used since they started, s (summed over
  // the workers; /proc/PID/stat, 10 ms resolution; a restarted worker starts again at 0).
  double WorkerCpuSeconds() const;

 private:
  struct Worker {
    pid_t pid = -1;
    int control = -1;  // learner's end of the socket pair
    int shm = -1;      // memfd
    WorkerSlot* slot = nullptr;
    std::uint8_t* bev = nullptr;
    std::uint8_t* predictor_area = nullptr;  // with predictors_
    std::size_t bytes = 0;
  };
  void Spawn(int i);
  void Kill(int i);
  void Restart(int i, const std::string& why);
  // Sends `cmd` to the listed workers and waits for each answer; returns per listed worker
  // 'K', 'E' (error: message in the slot) or 'D' (died / timed out).
  std::vector<char> Exchange(const std::vector<int>& ids, char cmd);
  // The same with one command per listed worker.
  std::vector<char> Exchange(const std::vector<int>& ids, const std::vector<char>& cmds);
  // Exchange's halves: Send writes the commands and returns per listed worker 0 (sent) or 'D';
  // Await waits for the answers of those with 0 (predictor requests served on the way).
  std::vector<char> Send(const std::vector<int>& ids, const std::vector<char>& cmds);
  std::vector<char> Await(const std::vector<int>& ids, std::vector<char> reply);
  // Writes `spec` (and the expert flag) to worker i's slot, for an 'R'.
  void WriteSpec(int i, const EpisodeSpec& spec);
  // Runs the predictor requests of the workers whose reply is 'P' and lets them go on (reply
  // back to 0, waiting); 'D' for those that cannot be answered.
  void ServePredictors(const std::vector<int>& ids, std::vector<char>& reply);

  std::vector<std::string> argv_;
  ObservationShape shape_;
  double timeout_;
  std::vector<Worker> workers_;
  std::vector<char> in_flight_;  // per worker, between BeginStep and FinishStep: 0 sent, 'D' failed
  int restarts_ = 0;
  bool expert_ = false;
  std::shared_ptr<PredictorServer> predictors_;
};

}  // namespace sd
