// The C++ reference runs the Python package is checked and benchmarked against, in the same
// process: an episode's hash straight from DrivingEnv (tests/python compare it with the hash
// of the same episode seen through sumodrive.make), and the C++ step rates of the
// privileged env (as `sumodrive bench`'s privileged_env stage) and of the worker VecEnv.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "bindings/bindings.hpp"
#include "bindings/py_env.hpp"
#include "bindings/py_vec_env.hpp"
#include "experiments/run_fingerprint.hpp"

namespace py = pybind11;

namespace sd::py_bind {
namespace {

using Clock = std::chrono::steady_clock;
using sd::python::PyEnv;

// One step's digest: the hashes of the BEV and measurement bytes, the reward and the events
// (sumodrive/determinism.py builds the same line from the Python side).
std::string StepDigest(const Observation& o, double reward, const EventList& events) {
  std::string line = StableHash(std::string(o.bev.begin(), o.bev.end())) + " " +
                     StableHash(std::string(reinterpret_cast<const char*>(o.measurements.data()),
                                            o.measurements.size() * sizeof(float)));
  char buf[64];
  std::snprintf(buf, sizeof(buf), " %.17g", reward);
  line += buf;
  for (const Event& e : events) {
    std::snprintf(buf, sizeof(buf), " %s@%.6f:%d", EventName(e.type), e.t, e.actor);
    line += buf;
  }
  return line + "\n";
}

// Reset(seed, route), then the given actions until the episode ends: the episode's hash.
py::dict EpisodeHash(const std::string& config, const std::string& overrides, const std::string& termination, int route,
                     std::uint64_t seed, py::array_t<double, py::array::c_style | py::array::forcecast> a) {
  PyEnv env(config, overrides, termination);
  env.Reset(seed, route, -1);
  std::string all = StepDigest(env.env().observation(), 0.0, {});
  int steps = 0;
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    const StepResult r = env.Step({a.at(i, 0), a.at(i, 1)});
    all += StepDigest(env.env().observation(), r.reward, r.info.events);
    ++steps;
    if (r.terminated || r.truncated) break;
  }
  py::dict d;
  d["hash"] = StableHash(all);
  d["steps"] = steps;
  return d;
}

// Seconds of DrivingEnv::Step alone over `steps` steps of `env` driven by the autopilot (as
// bench's privileged_env); a finished episode is followed by seed `*seed` + 1 (untimed).
double TimedExpertSteps(PyEnv& env, int steps, std::uint64_t* seed) {
  double seconds = 0;
  for (int i = 0; i < steps; ++i) {
    const std::array<double, 2> action = env.ExpertAction();
    const auto t0 = Clock::now();
    const StepResult r = env.Step(action);
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    if (r.terminated || r.truncated) {
      ++*seed;
      env.Reset(*seed, static_cast<int>(*seed % env.routes().size()), -1);
    }
  }
  return seconds;
}

// Steps per second of DrivingEnv::Step alone, driven by the autopilot (as bench's privileged_env).
double PrivilegedEnvRate(const std::string& config, const std::string& overrides, int steps) {
  PyEnv env(config, overrides, "leaderboard");
  std::uint64_t seed = 0;
  env.Reset(seed, 0, -1);
  return steps / TimedExpertSteps(env, steps, &seed);
}

// Per env the episodes (seed, route) the rate run takes in turn, cycling through them.
using EpisodeList = std::vector<std::vector<std::pair<std::uint64_t, int>>>;

// The C++ side of the vector env bench: a PyVecEnv over the package's workers stepped with
// action (0.5, 0), each finished env reset at once (as the trainer does) with its next
// episode of `episodes` (none listed: env i always runs seed i on route i). Run(k) steps k
// times and returns the seconds it took, so the bench can interleave it with the Python side.
class VecEnvReference {
 public:
  VecEnvReference(const std::string& worker, const std::string& config, const std::string& overrides, int num_envs,
                  EpisodeList episodes)
      : v_(worker, config, overrides, "training", num_envs, 120.0),
        episodes_(std::move(episodes)),
        next_(static_cast<std::size_t>(num_envs), 0) {
    std::vector<int> all;
    std::vector<EpisodeSpec> specs;
    for (int i = 0; i < num_envs; ++i) {
      all.push_back(i);
      specs.push_back(Next(i));
    }
    v_.Reset(all, specs);
  }

  double Run(int steps) {
    const std::vector<std::array<float, 2>> actions(static_cast<std::size_t>(v_.size()), {0.5f, 0.f});
    const auto t0 = Clock::now();
    for (int k = 0; k < steps; ++k) {
      v_.Step(actions);
      std::vector<int> done;
      std::vector<EpisodeSpec> again;
      for (int i = 0; i < v_.size(); ++i)
        if (v_.slot(i).terminated || v_.slot(i).truncated) {
          done.push_back(i);
          again.push_back(Next(i));
        }
      if (!done.empty()) v_.Reset(done, again);
    }
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }

 private:
  EpisodeSpec Next(int i) {
    EpisodeSpec s;
    s.seed = static_cast<std::uint64_t>(i);
    s.route = i % static_cast<int>(v_.route_ids().size());
    const auto k = static_cast<std::size_t>(i);
    if (k < episodes_.size() && !episodes_[k].empty()) {
      const auto& e = episodes_[k][next_[k]++ % episodes_[k].size()];
      s.seed = e.first;
      s.route = e.second;
    }
    s.vehicles = v_.config().env.traffic.vehicles;
    s.pedestrians = v_.config().env.traffic.pedestrians;
    return s;
  }

  sd::python::PyVecEnv v_;
  EpisodeList episodes_;
  std::vector<std::size_t> next_;
};

// Env steps per second of the worker VecEnv over `steps` steps (VecEnvReference).
double VecEnvRate(const std::string& worker, const std::string& config, const std::string& overrides, int num_envs,
                  int steps, const EpisodeList& episodes) {
  VecEnvReference ref(worker, config, overrides, num_envs, episodes);
  return static_cast<double>(steps) * num_envs / ref.Run(steps);
}

}  // namespace

void BindReference(py::module_& m) {
  m.def("reference_episode_hash", &EpisodeHash, py::arg("config"), py::arg("overrides"), py::arg("termination"),
        py::arg("route"), py::arg("seed"), py::arg("actions"));
  m.def("privileged_env_rate", &PrivilegedEnvRate, py::arg("config"), py::arg("overrides"), py::arg("steps"),
        py::call_guard<py::gil_scoped_release>());
  m.def(
      "timed_expert_steps",
      [](PyEnv& env, int steps, std::uint64_t seed) {
        if (!env.episode_started()) env.Reset(seed, 0, -1);
        return TimedExpertSteps(env, steps, &seed);
      },
      py::arg("env"), py::arg("steps"), py::arg("seed") = 0, py::call_guard<py::gil_scoped_release>(),
      "Seconds of the C++ Step alone over `steps` autopilot steps of a sumodrive.make env's _core");
  m.def("vec_env_rate", &VecEnvRate, py::arg("worker"), py::arg("config"), py::arg("overrides"), py::arg("num_envs"),
        py::arg("steps"), py::arg("episodes") = EpisodeList{}, py::call_guard<py::gil_scoped_release>());
  py::class_<VecEnvReference>(m, "VecEnvReference", "The C++ vector env of the overhead bench, run in chunks")
      .def(py::init<const std::string&, const std::string&, const std::string&, int, EpisodeList>(), py::arg("worker"),
           py::arg("config"), py::arg("overrides"), py::arg("num_envs"), py::arg("episodes") = EpisodeList{},
           py::call_guard<py::gil_scoped_release>())
      .def("run", &VecEnvReference::Run, py::arg("steps"), py::call_guard<py::gil_scoped_release>());
}

}  // namespace sd::py_bind
