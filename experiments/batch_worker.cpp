#include "experiments/batch_worker.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "core/config_error.hpp"
#include "core/runtime_failure.hpp"
#include "experiments/batch_scene.hpp"
#include "experiments/episode_runner.hpp"
#include "experiments/run_fingerprint.hpp"
#include "sumo_bridge/sumo_server_died.hpp"

namespace sd {
namespace {

void WriteLine(int fd, const std::string& line) {
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = write(fd, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw RuntimeFailure(std::string("batch-worker: cannot send a result: ") + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

// The signal the test hook variable `var` (ROUTE:SEED:SIG) asks for in (route, seed), or 0.
int TestCrashSignal(const char* var, const std::string& route, int seed) {
  const char* spec = std::getenv(var);
  if (!spec) return 0;
  const std::string want = route + ":" + std::to_string(seed) + ":";
  const std::string s = spec;
  if (s.rfind(want, 0) != 0) return 0;
  const std::string sig = s.substr(want.size());
  if (sig == "SEGV") return SIGSEGV;
  if (sig == "ABRT") return SIGABRT;
  if (sig == "BUS") return SIGBUS;
  if (sig == "KILL") return SIGKILL;
  return 0;
}

// Sends `sig` to every child process of this one (the libtraci SUMO server); how many.
int SignalChildren(int sig) {
  int n = 0;
  const std::string me = std::to_string(getpid());
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const std::size_t paren = line.rfind(')');  // "pid (comm) state ppid ..."
    std::istringstream rest(paren == std::string::npos ? "" : line.substr(paren + 1));
    std::string state, ppid;
    if (rest >> state >> ppid && ppid == me && kill(std::stoi(entry.path().filename().string()), sig) == 0) ++n;
  }
  return n;
}

// The on_tick of an episode: at tick 20 raises the crash hook's signal, or sends the server
// hook's signal to the SUMO server (SUMODRIVE_TEST_KILL_SUMO_SERVER); nothing without them.
std::function<void(const DrivingEnv&, const Agent&)> CrashHook(const std::string& route, int seed) {
  const int sig = TestCrashSignal("SUMODRIVE_TEST_CRASH_EPISODE", route, seed);
  const int server_sig = TestCrashSignal("SUMODRIVE_TEST_KILL_SUMO_SERVER", route, seed);
  if (sig == 0 && server_sig == 0) return {};
  return [sig, server_sig, route, seed, tick = 0](const DrivingEnv&, const Agent&) mutable {
    if (++tick != 20) return;
    const rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);  // no core file in the working folder (children inherit it)
    if (server_sig != 0) {
      const int n = SignalChildren(server_sig);
      std::fprintf(stderr, "batch-worker: test hook: sent signal %d to %d SUMO server(s) in %s seed %d\n", server_sig,
                   n, route.c_str(), seed);
      return;
    }
    std::fprintf(stderr, "batch-worker: test hook: raising signal %d in %s seed %d\n", sig, route.c_str(), seed);
    std::fflush(stderr);
    std::raise(sig);
  };
}

bool IsStopSignal(int sig) { return sig == SIGINT || sig == SIGTERM || sig == SIGHUP; }

// Runs one requested episode. When the libtraci SUMO server dies by a signal the episode is
// recorded crashed (DS, RC, IS 0) and `*server_signal` is set: the scene cannot run another.
EpisodeResult RunRequested(BatchScene& scene, const Route& route, int seed, int* server_signal) {
  try {
    return RunEpisode(*scene.env, *scene.agent, route, seed, CrashHook(route.name, seed));
  } catch (const SumoServerDied& e) {
    const int sig = e.signal();
    *server_signal = sig;
    std::fprintf(stderr, "batch-worker: %s seed %d: %s\n", route.name.c_str(), seed, e.what());
    EpisodeResult r = CrashedEpisode(route.name, seed, sig, {});
    r.crash_reason = "the SUMO server died (signal " + std::to_string(sig) + ", " + strsignal(sig) + ")";
    return r;
  }
}

}  // namespace

int RunBatchWorker(const BatchWorkerOptions& opt) {
  // Processes this worker starts (a libtraci SUMO server) must not hold the result pipe open.
  fcntl(opt.result_fd, F_SETFD, FD_CLOEXEC);
  std::unique_ptr<BatchScene> scene = MakeBatchScene(opt.config_file, opt.agent);
  const std::string diff =
      FingerprintDifference(nlohmann::json::parse(opt.fingerprint), RunFingerprint(scene->config, opt.agent));
  if (!diff.empty())
    throw ConfigError(opt.config_file, "fingerprint", "changed while the batch ran: another " + diff,
                      "do not edit the config or checkpoint of a running batch");
  char buf[128];
  while (std::fgets(buf, sizeof(buf), stdin)) {
    int index = -1, seed = 0;
    if (std::sscanf(buf, "%d %d", &index, &seed) != 2 || index < 0 || index >= static_cast<int>(scene->routes.size()))
      throw RuntimeFailure(std::string("batch-worker: bad request '") + buf + "'");
    const Route& route = scene->routes[static_cast<std::size_t>(index)];
    int server_signal = 0;
    const EpisodeResult r = RunRequested(*scene, route, seed, &server_signal);
    // A server stopped with the batch (Ctrl-C reaches the whole process group) is no crash:
    // the batch reads 130/143 as interrupted and reruns the episode on --resume.
    if (IsStopSignal(server_signal)) return 128 + (server_signal == SIGINT ? SIGINT : SIGTERM);
    WriteLine(opt.result_fd, EpisodeToJson(r).dump() + "\n");
    if (server_signal != 0) return 0;  // the batch starts a fresh worker for the next episode
  }
  return 0;
}

}  // namespace sd
