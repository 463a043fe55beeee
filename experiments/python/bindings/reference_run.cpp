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

// Steps per second of DrivingEnv::Step alone, driven by the autopilot (as bench's privileged_env).
double PrivilegedEnvRate(const std::string& config, const std::string& overrides, int steps) {
  PyEnv env(config, overrides, "leaderboard");
  double seconds = 0;
  std::uint64_t seed = 0;
  env.Reset(seed, 0, -1);
  for (int i = 0; i < steps; ++i) {
    const std::array<double, 2> action = env.ExpertAction();
    const auto t0 = Clock::now();
    const StepResult r = env.Step(action);
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    if (r.terminated || r.truncated) {
      ++seed;
      env.Reset(seed, static_cast<int>(seed % env.routes().size()), -1);
    }
  }
  return steps / seconds;
}

// Env steps per second of the worker VecEnv (all envs stepped `steps` times, action (0.5, 0)).
double VecEnvRate(const std::string& worker, const std::string& config, const std::string& overrides, int num_envs,
                  int steps) {
  sd::python::PyVecEnv v(worker, config, overrides, "training", num_envs, 120.0);
  std::vector<int> all;
  std::vector<EpisodeSpec> specs;
  for (int i = 0; i < num_envs; ++i) {
    all.push_back(i);
    EpisodeSpec s;
    s.seed = static_cast<std::uint64_t>(i);
    s.route = i % static_cast<int>(v.route_ids().size());
    s.vehicles = v.config().env.traffic.vehicles;
    s.pedestrians = v.config().env.traffic.pedestrians;
    specs.push_back(s);
  }
  v.Reset(all, specs);
  const std::vector<std::array<float, 2>> actions(static_cast<std::size_t>(num_envs), {0.5f, 0.f});
  const auto t0 = Clock::now();
  for (int k = 0; k < steps; ++k) {
    v.Step(actions);
    std::vector<int> done;
    std::vector<EpisodeSpec> again;
    for (int i = 0; i < num_envs; ++i)
      if (v.slot(i).terminated || v.slot(i).truncated) {
        done.push_back(i);
        again.push_back(specs[static_cast<std::size_t>(i)]);
      }
    if (!done.empty()) v.Reset(done, again);
  }
  return static_cast<double>(steps) * num_envs / std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

void BindReference(py::module_& m) {
  m.def("reference_episode_hash", &EpisodeHash, py::arg("config"), py::arg("overrides"), py::arg("termination"),
        py::arg("route"), py::arg("seed"), py::arg("actions"));
  m.def("privileged_env_rate", &PrivilegedEnvRate, py::arg("config"), py::arg("overrides"), py::arg("steps"),
        py::call_guard<py::gil_scoped_release>());
  m.def("vec_env_rate", &VecEnvRate, py::arg("worker"), py::arg("config"), py::arg("overrides"), py::arg("num_envs"),
        py::arg("steps"), py::call_guard<py::gil_scoped_release>());
}

}  // namespace sd::py_bind
