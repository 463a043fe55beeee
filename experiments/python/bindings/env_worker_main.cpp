// The env worker program of sumodrive.make_vec (build/python/sumodrive/env_worker): one
// DrivingEnv on the config (with the Python caller's overrides) and its routes, serving the
// VecEnv protocol of rl/env_worker.hpp. VecEnv runs it as
//   env_worker --config FILE --termination training|leaderboard [--overrides YAML]
//              --control-fd 3 --shm-fd 4 --slot I
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "bindings/config_overrides.hpp"
#include "experiments/route_set.hpp"
#include "rl/env_worker.hpp"

namespace {

// The value after `flag` in argv, or `fallback`.
std::string Flag(int argc, char** argv, const std::string& flag, const std::string& fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (argv[i] == flag) return argv[i + 1];
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string config_file = Flag(argc, argv, "--config", "");
    const sd::ExperimentConfig config =
        sd::python::LoadConfigWithOverrides(config_file, Flag(argc, argv, "--overrides", ""));
    const sd::EnvConfig env = sd::python::EnvConfigFor(config, Flag(argc, argv, "--termination", "training"));
    const int control_fd = std::atoi(Flag(argc, argv, "--control-fd", "-1").c_str());
    const int shm_fd = std::atoi(Flag(argc, argv, "--shm-fd", "-1").c_str());
    if (control_fd < 0 || shm_fd < 0) {
      std::fprintf(stderr, "env_worker: run by sumodrive.make_vec (--control-fd and --shm-fd missing)\n");
      return 2;
    }
    return sd::RunEnvWorker(
        env, [&](sd::TrafficSim& sim) { return sd::PlanRoutes(config, sim); }, control_fd, shm_fd);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "env_worker: %s\n", e.what());
    return 2;
  }
}
