#include "rl/vec_env.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <new>
#include <sstream>
#include <stdexcept>

namespace sd {

VecEnv::VecEnv(std::vector<std::string> worker_argv, int n, ObservationShape shape, double timeout,
               std::shared_ptr<PredictorServer> predictors)
    : argv_(std::move(worker_argv)),
      shape_(shape),
      timeout_(timeout),
      workers_(static_cast<std::size_t>(n)),
      predictors_(std::move(predictors)) {
  signal(SIGPIPE, SIG_IGN);  // a dead worker's socket must give EPIPE, not kill the learner
  for (int i = 0; i < n; ++i) Spawn(i);
  std::vector<int> all;
  for (int i = 0; i < n; ++i) all.push_back(i);
  // Wait for every worker's hello.
  for (int i : all) {
    pollfd p{workers_[i].control, POLLIN, 0};
    char c = 0;
    const int r = poll(&p, 1, static_cast<int>(timeout_ * 1000));
    if (r <= 0 || ::read(workers_[i].control, &c, 1) != 1 || c != 'H') {
      const std::string msg = c == 'E' ? workers_[i].slot->message : "no answer";
      for (int k = 0; k < n; ++k) Kill(k);
      throw std::runtime_error("env worker " + std::to_string(i) + " failed to start: " + msg);
    }
  }
}

VecEnv::~VecEnv() {
  for (int i = 0; i < size(); ++i) {
    Worker& w = workers_[i];
    if (w.control >= 0) {
      const char q = 'Q';
      (void)!::write(w.control, &q, 1);
    }
  }
  for (int i = 0; i < size(); ++i) Kill(i);
}

void VecEnv::Spawn(int i) {
  Worker& w = workers_[i];
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) throw std::runtime_error("socketpair failed");
  w.shm = memfd_create("sumodrive-worker", MFD_CLOEXEC);
  if (w.shm < 0) throw std::runtime_error("memfd_create failed");
  const std::size_t area_offset = WorkerPredictorOffset(shape_.channels, shape_.height, shape_.width);
  const std::size_t predictor_bytes = predictors_ ? predictors_->area().bytes : 0;
  w.bytes = predictors_ ? area_offset + predictor_bytes : WorkerSlotBytes(shape_.channels, shape_.height, shape_.width);
  if (shape_.camera_bytes > 0)
    w.bytes = WorkerCameraOffset(shape_.channels, shape_.height, shape_.width, predictor_bytes) + shape_.camera_bytes;
  if (ftruncate(w.shm, static_cast<off_t>(w.bytes)) != 0) throw std::runtime_error("ftruncate failed");
  void* mem = mmap(nullptr, w.bytes, PROT_READ | PROT_WRITE, MAP_SHARED, w.shm, 0);
  if (mem == MAP_FAILED) throw std::runtime_error("mmap failed");
  w.slot = new (mem) WorkerSlot();
  w.slot->channels = shape_.channels;
  w.slot->height = shape_.height;
  w.slot->width = shape_.width;
  w.slot->measurements = shape_.measurements;
  w.slot->camera_bytes = shape_.camera_bytes;
  w.bev = static_cast<std::uint8_t*>(mem) + WorkerBevOffset();
  if (predictors_) {
    w.slot->predictor_bytes = predictors_->area().bytes;
    w.predictor_area = static_cast<std::uint8_t*>(mem) + area_offset;
  }

  std::vector<std::string> args = argv_;
  args.insert(args.end(), {"--control-fd", "3", "--shm-fd", "4", "--slot", std::to_string(i)});
  std::vector<char*> cargs;
  for (auto& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    if (dup2(sv[1], 3) < 0 || dup2(w.shm, 4) < 0) _exit(127);
    execv(cargs[0], cargs.data());
    _exit(127);
  }
  close(sv[1]);
  w.control = sv[0];
  w.pid = pid;
}

void VecEnv::Kill(int i) {
  Worker& w = workers_[i];
  if (w.pid > 0) {
    // Give a quitting worker a moment, then make sure.
    for (int k = 0; k < 50; ++k) {
      if (waitpid(w.pid, nullptr, WNOHANG) == w.pid) {
        w.pid = -1;
        break;
      }
      if (k == 0) continue;
      if (k == 10) ::kill(w.pid, SIGKILL);
      usleep(10000);
    }
    if (w.pid > 0) {
      ::kill(w.pid, SIGKILL);
      waitpid(w.pid, nullptr, 0);
      w.pid = -1;
    }
  }
  if (w.control >= 0) close(w.control);
  if (w.slot) munmap(w.slot, w.bytes);
  if (w.shm >= 0) close(w.shm);
  w = Worker{};
}

void VecEnv::Restart(int i, const std::string& why) {
  std::fprintf(stderr, "sumodrive: env worker %d (pid %d) %s; restarting it, its episode is dropped\n", i,
               static_cast<int>(workers_[i].pid), why.c_str());
  if (workers_[i].pid > 0) ::kill(workers_[i].pid, SIGKILL);
  Kill(i);
  Spawn(i);
  ++restarts_;
  pollfd p{workers_[i].control, POLLIN, 0};
  char c = 0;
  if (poll(&p, 1, static_cast<int>(timeout_ * 1000)) <= 0 || ::read(workers_[i].control, &c, 1) != 1 || c != 'H')
    throw std::runtime_error("env worker " + std::to_string(i) +
                             " could not be restarted: " + (c == 'E' ? workers_[i].slot->message : "no answer"));
}

std::vector<char> VecEnv::Exchange(const std::vector<int>& ids, char cmd) {
  return Exchange(ids, std::vector<char>(ids.size(), cmd));
}

std::vector<char> VecEnv::Exchange(const std::vector<int>& ids, const std::vector<char>& cmds) {
  return Await(ids, Send(ids, cmds));
}

std::vector<char> VecEnv::Send(const std::vector<int>& ids, const std::vector<char>& cmds) {
  std::vector<char> reply(ids.size(), 0);
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (::write(workers_[ids[k]].control, &cmds[k], 1) != 1) reply[k] = 'D';
  return reply;
}

std::vector<char> VecEnv::Await(const std::vector<int>& ids, std::vector<char> reply) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_);
  while (true) {
    std::vector<pollfd> fds;
    std::vector<std::size_t> which;
    for (std::size_t k = 0; k < ids.size(); ++k)
      if (reply[k] == 0) {
        fds.push_back({workers_[ids[k]].control, POLLIN, 0});
        which.push_back(k);
      }
    if (fds.empty()) {
      if (std::find(reply.begin(), reply.end(), 'P') == reply.end()) break;
      ServePredictors(ids, reply);  // every worker asked or finished: one batch for all
      continue;
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      for (std::size_t k : which) reply[k] = 'D';
      break;
    }
    const int r = poll(fds.data(), fds.size(), static_cast<int>(left.count()));
    if (r < 0 && errno == EINTR) continue;
    for (std::size_t j = 0; j < fds.size(); ++j) {
      if (!(fds[j].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char c = 0;
      const ssize_t n = ::read(fds[j].fd, &c, 1);
      reply[which[j]] = n == 1 ? c : 'D';
    }
  }
  return reply;
}

void VecEnv::ServePredictors(const std::vector<int>& ids, std::vector<char>& reply) {
  std::vector<WorkerSlot*> slots;
  std::vector<std::uint8_t*> areas;
  std::vector<std::size_t> asked;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (reply[k] != 'P') continue;
    if (!predictors_) {
      reply[k] = 'D';  // a request nobody can answer: the worker is not ours
      continue;
    }
    slots.push_back(workers_[ids[k]].slot);
    areas.push_back(workers_[ids[k]].predictor_area);
    asked.push_back(k);
  }
  if (!asked.empty()) predictors_->Serve(slots, areas);
  const char go = 'G';
  for (std::size_t k : asked) reply[k] = ::write(workers_[ids[k]].control, &go, 1) == 1 ? 0 : 'D';
}

void VecEnv::WriteSpec(int i, const EpisodeSpec& spec) {
  WorkerSlot& s = *workers_[i].slot;
  s.seed = spec.seed;
  s.route = spec.route;
  s.vehicles = spec.vehicles;
  s.pedestrians = spec.pedestrians;
  s.start_offset = static_cast<float>(spec.start_offset);
  s.want_expert = expert_ ? 1 : 0;
}

std::vector<bool> VecEnv::Reset(const std::vector<int>& envs, const std::vector<EpisodeSpec>& specs) {
  std::vector<bool> restarted(envs.size(), false);
  for (int attempt = 0; attempt < 2; ++attempt) {
    std::vector<int> todo;
    std::vector<std::size_t> pos;
    for (std::size_t k = 0; k < envs.size(); ++k) {
      if (attempt == 1 && !restarted[k]) continue;
      WriteSpec(envs[k], specs[k]);
      todo.push_back(envs[k]);
      pos.push_back(k);
    }
    if (todo.empty()) break;
    const std::vector<char> reply = Exchange(todo, 'R');
    bool again = false;
    for (std::size_t j = 0; j < todo.size(); ++j) {
      if (reply[j] == 'K') continue;
      if (reply[j] == 'E')
        throw std::runtime_error("env worker " + std::to_string(todo[j]) +
                                 " failed to reset: " + workers_[todo[j]].slot->message);
      if (attempt == 1) throw std::runtime_error("env worker " + std::to_string(todo[j]) + " died twice in a reset");
      Restart(todo[j], "died during a reset");
      restarted[pos[j]] = true;
      again = true;
    }
    if (!again) break;
  }
  return restarted;
}

double VecEnv::WorkerCpuSeconds() const {
  static const double kTick = static_cast<double>(sysconf(_SC_CLK_TCK));
  double sum = 0;
  for (const Worker& w : workers_) {
    if (w.pid <= 0) continue;
    std::ifstream f("/proc/" + std::to_string(w.pid) + "/stat");
    const std::string line((std::istreambuf_iterator<char>(f)), {});
    const std::size_t close = line.rfind(')');  // the command name may hold spaces
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));  // fields from the 3rd (state) on
    std::string field;
    for (int k = 3; k < 14 && rest >> field; ++k) {
    }
    double utime = 0, stime = 0;
    if (rest >> utime >> stime) sum += (utime + stime) / kTick;
  }
  return sum;
}

std::vector<bool> VecEnv::Step(const std::vector<std::array<float, 2>>& actions) {
  std::vector<int> ids;
  for (int i = 0; i < size(); ++i) ids.push_back(i);
  BeginStep(ids, actions);
  return FinishStep(ids);
}

void VecEnv::BeginStep(const std::vector<int>& envs, const std::vector<std::array<float, 2>>& actions) {
  for (std::size_t k = 0; k < envs.size(); ++k) {
    workers_[envs[k]].slot->action[0] = actions[k][0];
    workers_[envs[k]].slot->action[1] = actions[k][1];
  }
  const std::vector<char> sent = Send(envs, std::vector<char>(envs.size(), 'S'));
  in_flight_.resize(workers_.size(), 0);
  for (std::size_t k = 0; k < envs.size(); ++k) in_flight_[envs[k]] = sent[k];
}

std::vector<bool> VecEnv::FinishStep(const std::vector<int>& envs) {
  std::vector<char> sent(envs.size(), 0);
  for (std::size_t k = 0; k < envs.size(); ++k) sent[k] = in_flight_.at(envs[k]);
  const std::vector<char> reply = Await(envs, sent);
  std::vector<bool> died(envs.size(), false);
  for (std::size_t k = 0; k < envs.size(); ++k) {
    const int i = envs[k];
    if (reply[k] == 'K') continue;
    if (reply[k] == 'E')
      throw std::runtime_error("env worker " + std::to_string(i) + " failed to step: " + workers_[i].slot->message);
    Restart(i, "died or stopped answering during a step");
    died[k] = true;
  }
  return died;
}

std::vector<bool> VecEnv::StepOrReset(const std::vector<std::array<float, 2>>& actions,
                                      const std::vector<int>& reset_envs, const std::vector<EpisodeSpec>& specs) {
  std::vector<int> ids;
  std::vector<char> cmds(static_cast<std::size_t>(size()), 'S');
  for (std::size_t k = 0; k < reset_envs.size(); ++k) {
    WriteSpec(reset_envs[k], specs[k]);
    cmds[static_cast<std::size_t>(reset_envs[k])] = 'R';
  }
  for (int i = 0; i < size(); ++i) {
    workers_[i].slot->action[0] = actions[i][0];
    workers_[i].slot->action[1] = actions[i][1];
    ids.push_back(i);
  }
  const std::vector<char> reply = Exchange(ids, cmds);
  std::vector<bool> died(ids.size(), false);
  for (int i = 0; i < size(); ++i) {
    if (reply[i] == 'K') continue;
    const char* what = cmds[i] == 'R' ? "reset" : "step";
    if (reply[i] == 'E')
      throw std::runtime_error("env worker " + std::to_string(i) + " failed to " + what + ": " +
                               workers_[i].slot->message);
    Restart(i, std::string("died or stopped answering during a ") + what);
    died[i] = true;
  }
  return died;
}

}  // namespace sd
