// PyVecEnv: the C++ side of sumodrive.make_vec(): a VecEnv of env worker processes (one SUMO
// each, rl/vec_env.hpp) on an experiment config, with every worker's shared-memory slot
// mapped a second time into one contiguous range at a fixed stride, so the batch of BEVs
// (and of measurements) is one strided numpy array over the workers' own memory: no copy.
// A restarted worker gets a new slot; Remap() maps it into its place again.
#pragma once

#include <sys/types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "experiments/experiment_config.hpp"
#include "rl/vec_env.hpp"

namespace sd::python {

class PyVecEnv {
 public:
  // `worker_exe`: the package's env_worker program. ConfigError for a bad config.
  PyVecEnv(const std::string& worker_exe, const std::string& config_file, const std::string& overrides,
           const std::string& termination, int num_envs, double timeout);
  ~PyVecEnv();
  PyVecEnv(const PyVecEnv&) = delete;
  PyVecEnv& operator=(const PyVecEnv&) = delete;

  int size() const { return n_; }
  // Stops the workers; the mapped slots stay readable until destruction.
  void Close() { vec_.reset(); }
  bool closed() const { return !vec_; }
  const ObservationShape& shape() const { return shape_; }
  // (cameras, height px, width px) of the config's rig ((0, 0, 0) when cameras are off); the
  // images are at camera_offset() in each slot.
  std::array<int, 3> camera_shape() const;
  std::size_t camera_offset() const;
  const ExperimentConfig& config() const { return config_; }
  const std::vector<std::string>& route_ids() const { return route_ids_; }
  // Resets the listed envs; per listed env whether its worker was restarted on the way.
  std::vector<bool> Reset(const std::vector<int>& envs, const std::vector<EpisodeSpec>& specs);
  // Steps every env; per env whether its worker died and was restarted (no valid result).
  std::vector<bool> Step(const std::vector<std::array<float, 2>>& actions);
  // Steps every env but `reset_envs`, which start the episodes `specs` in the same exchange
  // (VecEnv::StepOrReset); per env whether its worker died and was restarted.
  std::vector<bool> StepOrReset(const std::vector<std::array<float, 2>>& actions, const std::vector<int>& reset_envs,
                                const std::vector<EpisodeSpec>& specs);
  const WorkerSlot& slot(int i) const { return vec_->slot(i); }
  VecEnv& vec() { return *vec_; }
  int restarts() const { return vec_->restarts(); }
  // Worker i's slot in the contiguous range (base() + i * stride()).
  std::uint8_t* base() const { return base_; }
  std::size_t stride() const { return stride_; }

 private:
  void MapAll();
  void Remap(int i);

  ExperimentConfig config_;
  std::vector<std::string> route_ids_;
  ObservationShape shape_;
  std::unique_ptr<VecEnv> vec_;
  int n_ = 0;
  std::uint8_t* base_ = nullptr;
  std::size_t stride_ = 0, reserved_ = 0;
  std::vector<pid_t> mapped_pid_;  // the worker whose slot is mapped at each place
};

}  // namespace sd::python
