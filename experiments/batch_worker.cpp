#include "experiments/batch_worker.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>

#include "core/config_error.hpp"
#include "core/runtime_failure.hpp"
#include "experiments/batch_scene.hpp"
#include "experiments/episode_runner.hpp"
#include "experiments/run_fingerprint.hpp"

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

// The signal SUMODRIVE_TEST_CRASH_EPISODE asks for in (route, seed), or 0.
int TestCrashSignal(const std::string& route, int seed) {
  const char* spec = std::getenv("SUMODRIVE_TEST_CRASH_EPISODE");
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

// The on_tick of an episode: raises the test hook's signal at tick 20 (none without it).
std::function<void(const DrivingEnv&, const Agent&)> CrashHook(const std::string& route, int seed) {
  const int sig = TestCrashSignal(route, seed);
  if (sig == 0) return {};
  return [sig, route, seed, tick = 0](const DrivingEnv&, const Agent&) mutable {
    if (++tick < 20) return;
    std::fprintf(stderr, "batch-worker: test hook: raising signal %d in %s seed %d\n", sig, route.c_str(), seed);
    std::fflush(stderr);
    const rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);  // no core file in the working folder
    std::raise(sig);
  };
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
    const EpisodeResult r = RunEpisode(*scene->env, *scene->agent, route, seed, CrashHook(route.name, seed));
    WriteLine(opt.result_fd, EpisodeToJson(r).dump() + "\n");
  }
  return 0;
}

}  // namespace sd
