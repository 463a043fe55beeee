#include "bindings/py_vec_env.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <stdexcept>

#include "bindings/config_overrides.hpp"
#include "core/channel_key.hpp"
#include "core/config_error.hpp"

namespace sd::python {

namespace {

ObservationShape ShapeOf(const EnvConfig& env) {
  ObservationShape s;
  s.channels = 0;
  bool red_light_measurement = false;
  for (ChannelKey key : AllChannelKeys()) {
    const SourceKind source = env.observation.source(key);
    s.channels += SourcePlanes(key, source);
    red_light_measurement = red_light_measurement || source == SourceKind::MeasurementBinary;
  }
  s.height = env.bev.height;
  s.width = env.bev.width;
  s.measurements = 6 + (red_light_measurement ? 1 : 0);
  if (env.cameras.enabled)
    for (const CameraSpec& c : env.cameras.rig.cameras) s.camera_bytes += std::size_t{3} * c.width * c.height;
  return s;
}

}  // namespace

PyVecEnv::PyVecEnv(const std::string& worker_exe, const std::string& config_file, const std::string& overrides,
                   const std::string& termination, int num_envs, double timeout)
    : config_(LoadConfigWithOverrides(config_file, overrides)) {
  if (num_envs < 1 || num_envs > 256)
    throw ConfigError("make_vec()", "num_envs", "expected 1 to 256 envs, got " + std::to_string(num_envs),
                      "one env is one SUMO process");
  if (!(timeout > 0)) throw ConfigError("make_vec()", "timeout", "expected seconds > 0");
  EnvConfigFor(config_, termination);  // checks `termination`
  route_ids_ = RouteIds(config_);
  if (route_ids_.empty()) throw ConfigError(config_.file, "routes", "the config selects no route");
  shape_ = ShapeOf(config_.env);
  std::vector<std::string> argv = {worker_exe, "--config", config_.file, "--termination", termination};
  if (!overrides.empty()) argv.insert(argv.end(), {"--overrides", overrides});
  vec_ = std::make_unique<VecEnv>(argv, num_envs, shape_, timeout);
  n_ = num_envs;
  MapAll();
}

std::array<int, 3> PyVecEnv::camera_shape() const {
  const CameraConfig& cams = config_.env.cameras;
  if (!cams.enabled || cams.rig.cameras.empty()) return {0, 0, 0};
  return {static_cast<int>(cams.rig.cameras.size()), cams.rig.cameras.front().height, cams.rig.cameras.front().width};
}

std::size_t PyVecEnv::camera_offset() const {
  return WorkerCameraOffset(shape_.channels, shape_.height, shape_.width, 0);
}

PyVecEnv::~PyVecEnv() {
  if (base_) munmap(base_, reserved_);
}

void PyVecEnv::MapAll() {
  const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  const std::size_t bytes = vec_->slot_bytes(0);
  stride_ = (bytes + page - 1) / page * page;
  reserved_ = stride_ * static_cast<std::size_t>(size());
  void* mem = mmap(nullptr, reserved_, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (mem == MAP_FAILED) throw std::runtime_error("make_vec: could not reserve the batched observation range");
  base_ = static_cast<std::uint8_t*>(mem);
  mapped_pid_.assign(static_cast<std::size_t>(size()), -1);
  for (int i = 0; i < size(); ++i) Remap(i);
}

void PyVecEnv::Remap(int i) {
  const std::size_t bytes = vec_->slot_bytes(i);
  void* at = base_ + stride_ * static_cast<std::size_t>(i);
  void* mem = mmap(at, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_FIXED, vec_->shm_fd(i), 0);
  if (mem != at) throw std::runtime_error("make_vec: could not map env worker " + std::to_string(i) + "'s slot");
  mapped_pid_[static_cast<std::size_t>(i)] = vec_->pid(i);
}

std::vector<bool> PyVecEnv::Reset(const std::vector<int>& envs, const std::vector<EpisodeSpec>& specs) {
  if (!vec_) throw std::runtime_error("reset() on a closed vector env");
  for (int i : envs)
    if (i < 0 || i >= size()) throw ConfigError("reset()", "env index", "out of range: " + std::to_string(i));
  std::vector<bool> restarted = vec_->Reset(envs, specs);
  for (int i = 0; i < size(); ++i)
    if (vec_->pid(i) != mapped_pid_[static_cast<std::size_t>(i)]) Remap(i);
  return restarted;
}

std::vector<bool> PyVecEnv::Step(const std::vector<std::array<float, 2>>& actions) {
  if (!vec_) throw std::runtime_error("step() on a closed vector env");
  std::vector<bool> died = vec_->Step(actions);
  for (int i = 0; i < size(); ++i)
    if (vec_->pid(i) != mapped_pid_[static_cast<std::size_t>(i)]) Remap(i);
  return died;
}

std::vector<bool> PyVecEnv::StepOrReset(const std::vector<std::array<float, 2>>& actions,
                                        const std::vector<int>& reset_envs, const std::vector<EpisodeSpec>& specs) {
  if (!vec_) throw std::runtime_error("step() on a closed vector env");
  for (int i : reset_envs)
    if (i < 0 || i >= size()) throw ConfigError("step()", "env index", "out of range: " + std::to_string(i));
  std::vector<bool> died = vec_->StepOrReset(actions, reset_envs, specs);
  for (int i = 0; i < size(); ++i)
    if (vec_->pid(i) != mapped_pid_[static_cast<std::size_t>(i)]) Remap(i);
  return died;
}

}  // namespace sd::python
