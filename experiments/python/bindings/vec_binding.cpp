// Python bindings of PyVecEnv (`sumodrive._core.VecEnv`): batched reset/step over the env
// worker processes; the batch's BEVs and measurements as strided numpy views of the workers'
// shared-memory slots (base: the vector env), valid until its next step/reset.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstddef>

#include "bindings/bindings.hpp"
#include "bindings/py_vec_env.hpp"
#include "core/config_error.hpp"
#include "core/episode_monitor.hpp"

namespace py = pybind11;

namespace sd::py_bind {
namespace {

using sd::python::PyVecEnv;

py::list ToList(const std::vector<bool>& v) {
  py::list out;
  for (bool b : v) out.append(b);
  return out;
}

// Per env: reward, terminated, truncated, route completion, end name, tick, expert action.
py::dict SlotResults(const PyVecEnv& v) {
  const int n = v.size();
  py::array_t<float> reward(n), rc(n), expert({n, 2});
  py::array_t<bool> term(n), trunc(n);
  py::array_t<std::int64_t> tick(n);
  py::list ends;
  for (int i = 0; i < n; ++i) {
    const WorkerSlot& s = v.slot(i);
    reward.mutable_at(i) = s.reward;
    term.mutable_at(i) = s.terminated != 0;
    trunc.mutable_at(i) = s.truncated != 0;
    rc.mutable_at(i) = s.route_completion;
    tick.mutable_at(i) = s.tick;
    expert.mutable_at(i, 0) = s.expert_action[0];
    expert.mutable_at(i, 1) = s.expert_action[1];
    ends.append(EpisodeEndName(static_cast<EpisodeEnd>(s.end)));
  }
  py::dict d;
  d["reward"] = reward;
  d["terminated"] = term;
  d["truncated"] = trunc;
  d["route_completion"] = rc;
  d["tick"] = tick;
  d["end"] = ends;
  d["expert_action"] = expert;
  return d;
}

py::list Reset(PyVecEnv& v, const std::vector<int>& envs, const std::vector<std::uint64_t>& seeds,
               const std::vector<int>& routes, const std::vector<double>& offsets) {
  if (seeds.size() != envs.size() || routes.size() != envs.size() || offsets.size() != envs.size())
    throw ConfigError("reset()", "seeds", "expected one seed, route and start offset per env");
  std::vector<EpisodeSpec> specs(envs.size());
  for (std::size_t k = 0; k < envs.size(); ++k) {
    specs[k].seed = seeds[k];
    specs[k].route = routes[k];
    specs[k].vehicles = v.config().env.traffic.vehicles;
    specs[k].pedestrians = v.config().env.traffic.pedestrians;
    specs[k].start_offset = offsets[k];
  }
  return ToList(v.Reset(envs, specs));
}

py::list Step(PyVecEnv& v, py::array_t<float, py::array::forcecast> actions) {
  if (actions.ndim() != 2 || actions.shape(0) != v.size() || actions.shape(1) != 2)
    throw ConfigError("step()", "actions",
                      "expected shape (" + std::to_string(v.size()) + ", 2) (acc, steer per env), got ndim " +
                          std::to_string(actions.ndim()),
                      "pass one [acc, steer] row per env");
  std::vector<std::array<float, 2>> a(static_cast<std::size_t>(v.size()));
  for (int i = 0; i < v.size(); ++i) {
    a[i] = {actions.at(i, 0), actions.at(i, 1)};
    if (!std::isfinite(a[i][0]) || !std::isfinite(a[i][1]))
      throw ConfigError("step()", "actions", "env " + std::to_string(i) + "'s action is NaN or infinite",
                        "check the policy's output");
  }
  std::vector<bool> died;
  {
    py::gil_scoped_release release;
    died = v.Step(a);
  }
  return ToList(died);
}

py::array BatchBev(py::object self) {
  PyVecEnv& v = self.cast<PyVecEnv&>();
  const ObservationShape& s = v.shape();
  const py::ssize_t n = v.size(), c = s.channels, h = s.height, w = s.width;
  const auto stride = static_cast<py::ssize_t>(v.stride());
  return py::array_t<std::uint8_t>({n, c, h, w}, {stride, h * w, w, py::ssize_t{1}}, v.base() + WorkerBevOffset(),
                                   self);
}

py::array BatchMeasurements(py::object self) {
  PyVecEnv& v = self.cast<PyVecEnv&>();
  const py::ssize_t n = v.size(), m = v.shape().measurements;
  const auto* at = reinterpret_cast<const float*>(v.base() + offsetof(WorkerSlot, obs_measurements));
  return py::array_t<float>({n, m}, {static_cast<py::ssize_t>(v.stride()), py::ssize_t{sizeof(float)}}, at, self);
}

}  // namespace

void BindVecEnv(py::module_& m) {
  py::class_<PyVecEnv>(m, "VecEnv", "Env worker processes in lock-step (sumodrive.make_vec wraps it)")
      .def(py::init<const std::string&, const std::string&, const std::string&, const std::string&, int, double>(),
           py::arg("worker"), py::arg("config"), py::arg("overrides"), py::arg("termination"), py::arg("num_envs"),
           py::arg("timeout") = 120.0)
      .def_property_readonly("num_envs", &PyVecEnv::size)
      .def_property_readonly("channels", [](const PyVecEnv& v) { return v.shape().channels; })
      .def_property_readonly("height", [](const PyVecEnv& v) { return v.shape().height; })
      .def_property_readonly("width", [](const PyVecEnv& v) { return v.shape().width; })
      .def_property_readonly("num_measurements", [](const PyVecEnv& v) { return v.shape().measurements; })
      .def_property_readonly("dt", [](const PyVecEnv& v) { return v.config().env.dt; })
      .def_property_readonly("route_ids", &PyVecEnv::route_ids)
      .def_property_readonly("restarts", &PyVecEnv::restarts)
      .def("pid", [](PyVecEnv& v, int i) { return static_cast<int>(v.vec().pid(i)); })
      .def("request_expert_actions", [](PyVecEnv& v, bool on) { v.vec().RequestExpertActions(on); })
      .def("reset", &Reset)
      .def("step", &Step)
      .def("results", &SlotResults)
      .def("bev_view", &BatchBev)
      .def("measurements_view", &BatchMeasurements)
      .def("close", &PyVecEnv::Close);
}

}  // namespace sd::py_bind
