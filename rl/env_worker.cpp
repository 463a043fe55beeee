#include "rl/env_worker.hpp"

#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/metrics.hpp"
#include "perception/perception_stack.hpp"
#include "rl/autopilot.hpp"

namespace sd {

std::size_t WorkerBevOffset() { return (sizeof(WorkerSlot) + 63) / 64 * 64; }

std::size_t WorkerSlotBytes(int channels, int height, int width) {
  return WorkerBevOffset() + static_cast<std::size_t>(channels) * height * width;
}

std::size_t WorkerPredictorOffset(int channels, int height, int width) {
  return (WorkerSlotBytes(channels, height, width) + 63) / 64 * 64;
}

std::size_t WorkerCameraOffset(int channels, int height, int width, std::size_t predictor_bytes) {
  return (WorkerPredictorOffset(channels, height, width) + predictor_bytes + 63) / 64 * 64;
}

PredictorArea MakePredictorArea(std::size_t image_bytes, std::size_t bev_bytes, std::size_t plane_bytes) {
  auto up = [](std::size_t n) { return (n + 63) / 64 * 64; };
  PredictorArea a;
  a.images = 0;
  a.bev = up(image_bytes);
  a.road = a.bev + up(bev_bytes);
  a.lane = a.road + up(plane_bytes);
  a.route = a.lane + up(plane_bytes);
  a.bytes = a.route + up(plane_bytes);
  return a;
}

namespace {

bool ReadByte(int fd, char* c) {
  while (true) {
    const ssize_t n = ::read(fd, c, 1);
    if (n == 1) return true;
    if (n < 0 && errno == EINTR) continue;
    return false;
  }
}

bool WriteByte(int fd, char c) {
  while (true) {
    const ssize_t n = ::write(fd, &c, 1);
    if (n == 1) return true;
    if (n < 0 && errno == EINTR) continue;
    return false;
  }
}

void CopyObservation(const Observation& obs, WorkerSlot* slot, std::uint8_t* bev) {
  std::memcpy(bev, obs.bev.data(), obs.bev.size());
  const int m = std::min<int>(kMaxWorkerMeasurements, static_cast<int>(obs.measurements.size()));
  for (int i = 0; i < m; ++i) slot->obs_measurements[i] = obs.measurements[i];
  if (slot->camera_bytes > 0) {
    std::uint8_t* cams = reinterpret_cast<std::uint8_t*>(slot) +
                         WorkerCameraOffset(obs.channels, obs.height, obs.width, slot->predictor_bytes);
    std::memcpy(cams, obs.cameras.rgb.data(), std::min<std::size_t>(obs.cameras.rgb.size(), slot->camera_bytes));
  }
}

// The step's events, red light and (at the episode's end) score, into the slot.
void CopyStepInfo(const DrivingEnv& env, const StepResult& r, WorkerSlot* slot) {
  slot->affected_by_red_light = r.info.affected_by_red_light ? 1 : 0;
  slot->num_events = static_cast<std::int32_t>(r.info.events.size());
  for (std::size_t k = 0; k < r.info.events.size() && k < static_cast<std::size_t>(kMaxWorkerEvents); ++k) {
    const Event& e = r.info.events[k];
    slot->events[k] = {
        static_cast<std::int32_t>(e.type), e.actor, e.on_crossing ? 1 : 0, e.t, e.x, e.y, e.value, e.ego_speed};
  }
  slot->driving_score = slot->infraction_score = 0;
  if (!r.terminated && !r.truncated) return;
  const EpisodeMonitor& m = env.monitor();
  const RouteScore s = ScoreRoute(m.all_events(), m.route_completion(), m.outside_fraction());
  slot->driving_score = static_cast<float>(s.driving_score);
  slot->infraction_score = static_cast<float>(s.infraction_score);
}

// Bytes of the cameras' images for this config (0 when they are off).
std::size_t CameraBytes(const EnvConfig& env_config) {
  std::size_t bytes = 0;
  if (env_config.cameras.enabled)
    for (const CameraSpec& c : env_config.cameras.rig.cameras) bytes += std::size_t{3} * c.width * c.height;
  return bytes;
}

// The learner's shared-memory slot, mapped into this process: the WorkerSlot and, at
// WorkerBevOffset(), the BEV bytes.
struct MappedSlot {
  void* mem = nullptr;
  std::size_t bytes = 0;  // the whole mapping
  WorkerSlot* slot = nullptr;
  std::uint8_t* bev = nullptr;
};

bool MapSlot(int shm_fd, MappedSlot* m) {
  struct stat st {};
  if (fstat(shm_fd, &st) != 0) return false;
  void* mem = mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ | PROT_WRITE, MAP_SHARED, shm_fd, 0);
  if (mem == MAP_FAILED) return false;
  m->mem = mem;
  m->bytes = static_cast<std::size_t>(st.st_size);
  m->slot = static_cast<WorkerSlot*>(mem);
  m->bev = static_cast<std::uint8_t*>(mem) + WorkerBevOffset();
  return true;
}

// A worker's predictor runner: ships the models' inputs to the learner through the slot's
// predictor area and waits for its outputs (protocol: env_worker.hpp).
class RemoteRunner final : public PredictorRunner {
 public:
  RemoteRunner(WorkerSlot* slot, std::uint8_t* area, PredictorArea layout, int control_fd)
      : slot_(slot), area_(area), layout_(layout), control_fd_(control_fd) {}

  void RunCameraModels(const CameraImages& cams, std::uint8_t* bev_planes, float* stop_p) override {
    if (cams.rgb.size() > layout_.bev - layout_.images)
      throw std::logic_error("RemoteRunner: the camera images do not fit the predictor area");
    std::memcpy(area_ + layout_.images, cams.rgb.data(), cams.rgb.size());
    Ask(bev_planes != nullptr, stop_p != nullptr, false);
    if (bev_planes) std::memcpy(bev_planes, area_ + layout_.bev, layout_.road - layout_.bev);
    if (stop_p) *stop_p = slot_->stop_p;
  }

  void RunRoute(const std::uint8_t* road, const std::uint8_t* lane, const float* targets,
                std::uint8_t* route) override {
    const std::size_t plane = layout_.lane - layout_.road;
    std::memcpy(area_ + layout_.road, road, plane);
    std::memcpy(area_ + layout_.lane, lane, plane);
    std::memcpy(slot_->route_targets, targets, sizeof(slot_->route_targets));
    Ask(false, false, true);
    std::memcpy(route, area_ + layout_.route, plane);
  }

 private:
  void Ask(bool bev, bool stop, bool route) {
    slot_->want_bev = bev ? 1 : 0;
    slot_->want_stop = stop ? 1 : 0;
    slot_->want_route = route ? 1 : 0;
    char c = 0;
    if (!WriteByte(control_fd_, 'P') || !ReadByte(control_fd_, &c) || c != 'G')
      throw std::runtime_error("the learner did not answer a predictor request");
  }

  WorkerSlot* slot_;
  std::uint8_t* area_;
  PredictorArea layout_;
  int control_fd_;
};

// The imitation teacher drives to the reward's speed cap (ROACH's 6 m/s desired speed), not
// to the lane limit: a faster teacher would contradict the reward it is trained with.
AutopilotConfig TeacherConfig(const EnvConfig& env_config) {
  AutopilotConfig teacher;
  teacher.max_speed = env_config.reward.max_speed;
  return teacher;
}

// One worker's env, its autopilot teacher and its training routes, serving the learner's
// commands through the mapped slot and the control socket (protocol: env_worker.hpp).
class EnvWorker {
 public:
  EnvWorker(const EnvConfig& env_config, int control_fd, const MappedSlot& shm)
      : env_config_(env_config),
        control_fd_(control_fd),
        shm_(shm),
        slot_(shm.slot),
        expert_(TeacherConfig(env_config)) {}

  // Builds the env and its routes and checks its observation against the learner's. Returns
  // 0, or 4 after answering 'E'.
  int Start(const std::function<std::vector<Route>(TrafficSim&)>& plan_routes);
  // Answers commands until 'Q' or until the control socket closes.
  void Serve();

 private:
  // Answers 'E' with `what` in the slot; false when the socket is gone.
  bool Fail(const std::string& what);
  // "" when the env's observation fits the slot and matches the learner's shape, else why not.
  std::string ShapeMismatch() const;
  // With a predictor area in the slot, routes the env's predictors through the learner; "" or why not.
  std::string UseLearnerPredictors();
  // Runs command `cmd`; true when the slot holds the new state (answer 'K'), false after 'E'.
  bool Execute(char cmd);
  bool Reset();
  void Step();
  // The autopilot's action for the new state when the learner wants labels (0 at an episode's end).
  void Label(bool done);

  const EnvConfig& env_config_;
  const int control_fd_;
  const MappedSlot shm_;
  WorkerSlot* const slot_;
  std::unique_ptr<DrivingEnv> env_;
  Autopilot expert_;
  std::vector<Route> routes_;
};

int EnvWorker::Start(const std::function<std::vector<Route>(TrafficSim&)>& plan_routes) {
  try {
    env_ = std::make_unique<DrivingEnv>(env_config_);
    routes_ = plan_routes(env_->traffic());
    const std::string mismatch = ShapeMismatch();
    if (!mismatch.empty()) {
      Fail(mismatch);
      return 4;
    }
    if (routes_.empty()) {
      Fail("worker has no training routes");
      return 4;
    }
    if (const std::string why = UseLearnerPredictors(); !why.empty()) {
      Fail(why);
      return 4;
    }
  } catch (const std::exception& e) {
    Fail(std::string("worker start: ") + e.what());
    return 4;
  }
  return 0;
}

std::string EnvWorker::ShapeMismatch() const {
  const Observation& obs = env_->observation();
  const std::size_t need = WorkerSlotBytes(obs.channels, obs.height, obs.width);
  if (need > shm_.bytes || slot_->channels != obs.channels || slot_->height != obs.height ||
      slot_->width != obs.width || slot_->measurements != static_cast<int>(obs.measurements.size()))
    return "worker observation " + std::to_string(obs.channels) + "x" + std::to_string(obs.height) + "x" +
           std::to_string(obs.width) + " + " + std::to_string(obs.measurements.size()) +
           " measurements differs from the learner's";
  const std::size_t cams = slot_->camera_bytes;
  if (cams > 0 && (cams != CameraBytes(env_config_) ||
                   WorkerCameraOffset(obs.channels, obs.height, obs.width, slot_->predictor_bytes) + cams > shm_.bytes))
    return "worker camera images of " + std::to_string(CameraBytes(env_config_)) + " bytes differ from the learner's " +
           std::to_string(cams);
  return "";
}

std::string EnvWorker::UseLearnerPredictors() {
  const PerceptionStack* stack = env_->perception();
  if (slot_->predictor_bytes == 0) return "";
  if (!stack) return "the learner batches predictors, but this worker's observation has no predicted source";
  const Observation& obs = env_->observation();
  const std::size_t image_bytes = CameraBytes(env_config_);
  const std::size_t plane = static_cast<std::size_t>(obs.height) * obs.width;
  const PredictorArea layout =
      MakePredictorArea(image_bytes, static_cast<std::size_t>(stack->bev_classes()) * plane, plane);
  const std::size_t offset = WorkerPredictorOffset(obs.channels, obs.height, obs.width);
  if (layout.bytes != slot_->predictor_bytes || offset + layout.bytes > shm_.bytes)
    return "worker predictor area of " + std::to_string(layout.bytes) + " bytes differs from the learner's " +
           std::to_string(slot_->predictor_bytes);
  env_->UsePredictorRunner(
      std::make_shared<RemoteRunner>(slot_, static_cast<std::uint8_t*>(shm_.mem) + offset, layout, control_fd_));
  return "";
}

void EnvWorker::Serve() {
  char cmd = 0;
  while (ReadByte(control_fd_, &cmd)) {
    if (cmd == 'Q') break;
    try {
      if (!Execute(cmd)) continue;
      if (!WriteByte(control_fd_, 'K')) break;
    } catch (const std::exception& e) {
      if (!Fail(e.what())) break;
    }
  }
}

bool EnvWorker::Fail(const std::string& what) {
  std::snprintf(slot_->message, sizeof(slot_->message), "%s", what.c_str());
  return WriteByte(control_fd_, 'E');
}

bool EnvWorker::Execute(char cmd) {
  if (cmd == 'R') return Reset();
  if (cmd == 'S') {
    Step();
    return true;
  }
  Fail(std::string("unknown command byte ") + std::to_string(static_cast<int>(cmd)));
  return false;
}

// 'R': a new episode with the slot's seed, route, traffic and start offset.
bool EnvWorker::Reset() {
  if (slot_->route < 0 || slot_->route >= static_cast<int>(routes_.size())) {
    Fail("route index " + std::to_string(slot_->route) + " out of range");
    return false;
  }
  env_->traffic().SetPopulation(slot_->vehicles, slot_->pedestrians);
  const Route& route = routes_[static_cast<std::size_t>(slot_->route)];
  const Observation& obs =
      slot_->start_offset >= 0 ? env_->Reset(slot_->seed, route, slot_->start_offset) : env_->Reset(slot_->seed, route);
  CopyObservation(obs, slot_, shm_.bev);
  slot_->reward = 0;
  slot_->terminated = slot_->truncated = 0;
  slot_->end = 0;
  slot_->route_completion = 0;
  slot_->tick = env_->world().tick;
  slot_->affected_by_red_light = slot_->num_events = 0;
  slot_->driving_score = slot_->infraction_score = 0;
  expert_.Reset(slot_->seed);
  Label(false);
  return true;
}

// 'S': one step with the slot's action.
void EnvWorker::Step() {
  const StepResult r = env_->Step({slot_->action[0], slot_->action[1]});
  CopyObservation(env_->observation(), slot_, shm_.bev);
  slot_->reward = static_cast<float>(r.reward);
  slot_->terminated = r.terminated ? 1 : 0;
  slot_->truncated = r.truncated ? 1 : 0;
  slot_->end = static_cast<std::int32_t>(r.info.end);
  slot_->route_completion = static_cast<float>(r.info.route_completion);
  slot_->tick = env_->world().tick;
  CopyStepInfo(*env_, r, slot_);
  Label(r.terminated || r.truncated);
}

void EnvWorker::Label(bool done) {
  slot_->expert_action[0] = slot_->expert_action[1] = 0;
  if (!slot_->want_expert || done) return;
  const std::array<double, 2> a = expert_.Act(*env_);
  slot_->expert_action[0] = static_cast<float>(a[0]);
  slot_->expert_action[1] = static_cast<float>(a[1]);
}

}  // namespace

int RunEnvWorker(const EnvConfig& env_config, const std::function<std::vector<Route>(TrafficSim&)>& plan_routes,
                 int control_fd, int shm_fd) {
  // Ctrl-C reaches the whole process group: the learner decides when workers stop (they
  // also end when its socket closes).
  std::signal(SIGINT, SIG_IGN);
  MappedSlot shm;
  if (!MapSlot(shm_fd, &shm)) return 3;
  EnvWorker worker(env_config, control_fd, shm);
  if (const int status = worker.Start(plan_routes); status != 0) return status;
  if (!WriteByte(control_fd, 'H')) return 5;
  worker.Serve();
  munmap(shm.mem, shm.bytes);
  return 0;
}

}  // namespace sd
