// Python bindings of PyVecEnv (`sumodrive._core.VecEnv`): batched reset/step over the env
// worker processes; the batch's BEVs and measurements as strided numpy views of the workers'
// shared-memory slots (base: the vector env), valid until its next step/reset.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "bindings/bindings.hpp"
#include "bindings/py_vec_env.hpp"
#include "core/config_error.hpp"
#include "core/episode_monitor.hpp"
#include "core/infraction.hpp"

namespace py = pybind11;

namespace sd::py_bind {
namespace {

using sd::python::PyVecEnv;

py::list ToList(const std::vector<bool>& v) {
  py::list out;
  for (bool b : v) out.append(b);
  return out;
}

// A strided view of one WorkerSlot field over every env's slot: (n,) or (n, count) of T at
// `offset` bytes into each slot (base: the vector env; the slots stay mapped at their places).
template <typename T>
py::array SlotField(py::object self, std::size_t offset, py::ssize_t count) {
  PyVecEnv& v = self.cast<PyVecEnv&>();
  const auto stride = static_cast<py::ssize_t>(v.stride());
  const auto* at = reinterpret_cast<const T*>(v.base() + offset);
  if (count == 1) return py::array_t<T>({py::ssize_t{v.size()}}, {stride}, at, self);
  return py::array_t<T>({py::ssize_t{v.size()}, count}, {stride, py::ssize_t{sizeof(T)}}, at, self);
}

// The step's result fields as views, by name (sumodrive/vector.py makes them once).
py::dict ResultViews(py::object self) {
  py::dict d;
  d["reward"] = SlotField<float>(self, offsetof(WorkerSlot, reward), 1);
  d["terminated"] = SlotField<std::int32_t>(self, offsetof(WorkerSlot, terminated), 1);
  d["truncated"] = SlotField<std::int32_t>(self, offsetof(WorkerSlot, truncated), 1);
  d["end"] = SlotField<std::int32_t>(self, offsetof(WorkerSlot, end), 1);
  d["route_completion"] = SlotField<float>(self, offsetof(WorkerSlot, route_completion), 1);
  d["tick"] = SlotField<std::int64_t>(self, offsetof(WorkerSlot, tick), 1);
  d["expert_action"] = SlotField<float>(self, offsetof(WorkerSlot, expert_action), 2);
  d["affected_by_red_light"] = SlotField<std::int32_t>(self, offsetof(WorkerSlot, affected_by_red_light), 1);
  d["num_events"] = SlotField<std::int32_t>(self, offsetof(WorkerSlot, num_events), 1);
  d["driving_score"] = SlotField<float>(self, offsetof(WorkerSlot, driving_score), 1);
  d["infraction_score"] = SlotField<float>(self, offsetof(WorkerSlot, infraction_score), 1);
  return d;
}

// Per env the list of this step's events, as make()'s info["events"] (dicts of type, t, x, y,
// actor, value, ego_speed, on_crossing).
py::list StepEvents(const PyVecEnv& v) {
  py::list all;
  for (int i = 0; i < v.size(); ++i) {
    const WorkerSlot& s = v.slot(i);
    py::list events;
    for (int k = 0; k < s.num_events && k < kMaxWorkerEvents; ++k) {
      events.append(EventDict(s.events[k]));
    }
    all.append(events);
  }
  return all;
}

py::list EndNames() {
  py::list names;
  for (int e = 0; e <= static_cast<int>(EpisodeEnd::NumericalError); ++e)
    names.append(EpisodeEndName(static_cast<EpisodeEnd>(e)));
  return names;
}

std::vector<EpisodeSpec> Specs(const PyVecEnv& v, const std::vector<int>& envs, const std::vector<std::uint64_t>& seeds,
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
  return specs;
}

py::list Reset(PyVecEnv& v, const std::vector<int>& envs, const std::vector<std::uint64_t>& seeds,
               const std::vector<int>& routes, const std::vector<double>& offsets) {
  return ToList(v.Reset(envs, Specs(v, envs, seeds, routes, offsets)));
}

// One (acc, steer) row per env, finite; ConfigError naming the shape or the env otherwise.
std::vector<std::array<float, 2>> ActionRows(const PyVecEnv& v,
                                             const py::array_t<float, py::array::forcecast>& actions) {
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
  return a;
}

py::array ToArray(const std::vector<bool>& died) {
  py::array_t<bool> out(static_cast<py::ssize_t>(died.size()));
  for (std::size_t i = 0; i < died.size(); ++i) out.mutable_at(static_cast<py::ssize_t>(i)) = died[i];
  return out;
}

py::array Step(PyVecEnv& v, py::array_t<float, py::array::forcecast> actions) {
  const std::vector<std::array<float, 2>> a = ActionRows(v, actions);
  std::vector<bool> died;
  {
    py::gil_scoped_release release;
    died = v.Step(a);
  }
  return ToArray(died);
}

// Steps every env but `envs`, which are reset (seeds, routes, offsets) in the same exchange.
py::array StepOrReset(PyVecEnv& v, py::array_t<float, py::array::forcecast> actions, const std::vector<int>& envs,
                      const std::vector<std::uint64_t>& seeds, const std::vector<int>& routes,
                      const std::vector<double>& offsets) {
  const std::vector<std::array<float, 2>> a = ActionRows(v, actions);
  const std::vector<EpisodeSpec> specs = Specs(v, envs, seeds, routes, offsets);
  std::vector<bool> died;
  {
    py::gil_scoped_release release;
    died = v.StepOrReset(a, envs, specs);
  }
  return ToArray(died);
}

py::array BatchBev(py::object self) {
  PyVecEnv& v = self.cast<PyVecEnv&>();
  const ObservationShape& s = v.shape();
  const py::ssize_t n = v.size(), c = s.channels, h = s.height, w = s.width;
  const auto stride = static_cast<py::ssize_t>(v.stride());
  return py::array_t<std::uint8_t>({n, c, h, w}, {stride, h * w, w, py::ssize_t{1}}, v.base() + WorkerBevOffset(),
                                   self);
}

py::array BatchCameras(py::object self) {
  PyVecEnv& v = self.cast<PyVecEnv&>();
  const std::array<int, 3> c = v.camera_shape();
  const py::ssize_t n = v.size(), k = c[0], h = c[1], w = c[2];
  const auto stride = static_cast<py::ssize_t>(v.stride());
  return py::array_t<std::uint8_t>({n, k, h, w, py::ssize_t{3}},
                                   {stride, h * w * 3, w * 3, py::ssize_t{3}, py::ssize_t{1}},
                                   v.base() + v.camera_offset(), self);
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
      .def("step_or_reset", &StepOrReset)
      .def_property_readonly("camera_shape", &PyVecEnv::camera_shape)
      .def("result_views", &ResultViews)
      .def("step_events", &StepEvents)
      .def_static("end_names", &EndNames)
      .def("cameras_view", &BatchCameras)
      .def("bev_view", &BatchBev)
      .def("measurements_view", &BatchMeasurements)
      .def("close", &PyVecEnv::Close);
}

}  // namespace sd::py_bind
