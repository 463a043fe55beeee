#include "rl/env_worker.hpp"

#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>

#include "rl/autopilot.hpp"

namespace sd {

std::size_t WorkerBevOffset() { return (sizeof(WorkerSlot) + 63) / 64 * 64; }

std::size_t WorkerSlotBytes(int channels, int height, int width) {
  return WorkerBevOffset() + static_cast<std::size_t>(channels) * height * width;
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
}

}  // namespace

int RunEnvWorker(const EnvConfig& env_config, const std::function<std::vector<Route>(TrafficSim&)>& plan_routes,
                 int control_fd, int shm_fd) {
  // Ctrl-C reaches the whole process group: the learner decides when workers stop (they
  // also end when its socket closes).
  std::signal(SIGINT, SIG_IGN);
  struct stat st {};
  if (fstat(shm_fd, &st) != 0) return 3;
  void* mem = mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ | PROT_WRITE, MAP_SHARED, shm_fd, 0);
  if (mem == MAP_FAILED) return 3;
  auto* slot = static_cast<WorkerSlot*>(mem);
  auto* bev = static_cast<std::uint8_t*>(mem) + WorkerBevOffset();
  auto fail = [&](const std::string& what) {
    std::snprintf(slot->message, sizeof(slot->message), "%s", what.c_str());
    return WriteByte(control_fd, 'E');
  };
  std::unique_ptr<DrivingEnv> env;
  // The imitation teacher drives to the reward's speed cap (ROACH's 6 m/s desired speed), not
  // to the lane limit: a faster teacher would contradict the reward it is trained with.
  AutopilotConfig teacher;
  teacher.max_speed = env_config.reward.max_speed;
  Autopilot expert(teacher);
  auto label = [&](bool done) {
    slot->expert_action[0] = slot->expert_action[1] = 0;
    if (!slot->want_expert || done) return;
    const std::array<double, 2> a = expert.Act(*env);
    slot->expert_action[0] = static_cast<float>(a[0]);
    slot->expert_action[1] = static_cast<float>(a[1]);
  };
  std::vector<Route> routes;
  try {
    env = std::make_unique<DrivingEnv>(env_config);
    routes = plan_routes(env->traffic());
    const Observation& obs = env->observation();
    const std::size_t need = WorkerSlotBytes(obs.channels, obs.height, obs.width);
    if (need > static_cast<std::size_t>(st.st_size) || slot->channels != obs.channels ||
        slot->height != obs.height || slot->width != obs.width ||
        slot->measurements != static_cast<int>(obs.measurements.size())) {
      fail("worker observation " + std::to_string(obs.channels) + "x" + std::to_string(obs.height) + "x" +
           std::to_string(obs.width) + " + " + std::to_string(obs.measurements.size()) +
           " measurements differs from the learner's");
      return 4;
    }
    if (routes.empty()) {
      fail("worker has no training routes");
      return 4;
    }
  } catch (const std::exception& e) {
    fail(std::string("worker start: ") + e.what());
    return 4;
  }
  if (!WriteByte(control_fd, 'H')) return 5;
  char cmd = 0;
  while (ReadByte(control_fd, &cmd)) {
    try {
      if (cmd == 'Q') break;
      if (cmd == 'R') {
        if (slot->route < 0 || slot->route >= static_cast<int>(routes.size())) {
          fail("route index " + std::to_string(slot->route) + " out of range");
          continue;
        }
        env->traffic().SetPopulation(slot->vehicles, slot->pedestrians);
        const Route& route = routes[static_cast<std::size_t>(slot->route)];
        const Observation& obs = slot->start_offset >= 0 ? env->Reset(slot->seed, route, slot->start_offset)
                                                         : env->Reset(slot->seed, route);
        CopyObservation(obs, slot, bev);
        slot->reward = 0;
        slot->terminated = slot->truncated = 0;
        slot->end = 0;
        slot->route_completion = 0;
        slot->tick = env->world().tick;
        expert.Reset(slot->seed);
        label(false);
      } else if (cmd == 'S') {
        const StepResult r = env->Step({slot->action[0], slot->action[1]});
        CopyObservation(env->observation(), slot, bev);
        slot->reward = static_cast<float>(r.reward);
        slot->terminated = r.terminated ? 1 : 0;
        slot->truncated = r.truncated ? 1 : 0;
        slot->end = static_cast<std::int32_t>(r.info.end);
        slot->route_completion = static_cast<float>(r.info.route_completion);
        slot->tick = env->world().tick;
        label(r.terminated || r.truncated);
      } else {
        fail(std::string("unknown command byte ") + std::to_string(static_cast<int>(cmd)));
        continue;
      }
      if (!WriteByte(control_fd, 'K')) break;
    } catch (const std::exception& e) {
      if (!fail(e.what())) break;
    }
  }
  munmap(mem, static_cast<std::size_t>(st.st_size));
  return 0;
}

}  // namespace sd
