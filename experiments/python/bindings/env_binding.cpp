// Python bindings of PyEnv (`sumodrive._core.Env`): reset/step, the observation buffers as
// numpy views whose base is the env (valid until the next step/reset), the step's info as a
// dict, the colour BEV and the autopilot's action.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <opencv2/imgproc.hpp>

#include "bindings/bindings.hpp"
#include "bindings/py_env.hpp"
#include "core/config_error.hpp"
#include "render/bev/bev_spec.hpp"
#include "render/viz/color_bev.hpp"

namespace py = pybind11;

namespace sd::py_bind {
namespace {

using sd::python::PyEnv;

py::dict ScoreToDict(const RouteScore& s) {
  py::dict d;
  d["driving_score"] = s.driving_score;
  d["route_completion"] = s.route_completion;
  d["infraction_score"] = s.infraction_score;
  d["infractions"] = s.infractions;
  return d;
}

// The step's info: events, route completion, red light, reward terms; at the end the score.
py::dict StepInfo(PyEnv& e, const StepResult& r) {
  py::dict info;
  py::list events;
  for (const Event& ev : r.info.events) events.append(EventDict(ev));
  info["events"] = events;
  info["route_completion"] = r.info.route_completion;
  info["affected_by_red_light"] = r.info.affected_by_red_light;
  info["end"] = EpisodeEndName(r.info.end);
  info["tick"] = e.env().world().tick;
  const RewardTerms& t = r.info.reward;
  info["reward_terms"] = py::dict(py::arg("speed") = t.speed, py::arg("position") = t.position,
                                  py::arg("rotation") = t.rotation, py::arg("action") = t.action,
                                  py::arg("terminal") = t.terminal, py::arg("desired_speed") = t.desired_speed);
  if (r.terminated || r.truncated) {
    const RouteScore s = e.Score();
    info["driving_score"] = s.driving_score;
    info["infraction_score"] = s.infraction_score;
    info["infractions"] = s.infractions;
  }
  return info;
}

py::tuple Step(PyEnv& e, py::array_t<double, py::array::forcecast> action) {
  if (action.ndim() != 1 || action.shape(0) != 2) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < action.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(action.shape(i));
    throw ConfigError("step()", "action", "expected shape (2,) (acc, steer), got " + shape + ")",
                      "pass e.g. numpy.array([0.5, 0.0], dtype=numpy.float32)");
  }
  const StepResult r = e.Step({action.at(0), action.at(1)});
  return py::make_tuple(r.reward, r.terminated, r.truncated, StepInfo(e, r));
}

// The colour BEV (H, W, 3) RGB uint8 (a copy); planes as grey levels when the layout is not ROACH's 15.
py::array ColorBevArray(PyEnv& e, int scale) {
  const Observation& o = e.env().observation();
  cv::Mat rgb;
  if (o.channels == bev::kNumPlanes) {
    cv::cvtColor(ColorBev(o.bev.data(), e.env().config().bev, scale), rgb, cv::COLOR_BGR2RGB);
  } else {
    cv::Mat grey(o.height, o.width, CV_8UC1, cv::Scalar(0));
    for (int c = 0; c < o.channels; ++c)
      cv::max(grey,
              cv::Mat(o.height, o.width, CV_8UC1, const_cast<std::uint8_t*>(o.bev.data()) + c * o.height * o.width),
              grey);
    cv::Mat big;
    cv::resize(grey, big, {}, scale, scale, cv::INTER_NEAREST);
    cv::cvtColor(big, rgb, cv::COLOR_GRAY2RGB);
  }
  py::array_t<std::uint8_t> out({rgb.rows, rgb.cols, 3});
  for (int y = 0; y < rgb.rows; ++y)
    std::memcpy(out.mutable_data(y), rgb.ptr(y), static_cast<std::size_t>(rgb.cols) * 3);
  return out;
}

}  // namespace

void BindEnv(py::module_& m) {
  py::class_<PyEnv>(m, "Env", "One DrivingEnv on an experiment config (sumodrive.make wraps it)")
      .def(py::init<const std::string&, const std::string&, const std::string&>(), py::arg("config"),
           py::arg("overrides") = "", py::arg("termination") = "training")
      .def("route_ids",
           [](const PyEnv& e) {
             std::vector<std::string> ids;
             for (const Route& r : e.routes()) ids.push_back(r.name);
             return ids;
           })
      .def("route_index", &PyEnv::RouteIndex)
      .def("reset", &PyEnv::Reset, py::arg("seed"), py::arg("route"), py::arg("start_offset") = -1.0)
      .def("step", &Step)
      .def("expert_action", &PyEnv::ExpertAction)
      .def("score", [](const PyEnv& e) { return ScoreToDict(e.Score()); })
      .def("color_bev", &ColorBevArray, py::arg("scale") = 1)
      .def_property_readonly("dt", [](PyEnv& e) { return e.env().config().dt; })
      .def_property_readonly("channels", [](PyEnv& e) { return e.env().observation().channels; })
      .def_property_readonly("height", [](PyEnv& e) { return e.env().observation().height; })
      .def_property_readonly("width", [](PyEnv& e) { return e.env().observation().width; })
      .def_property_readonly("num_measurements",
                             [](PyEnv& e) { return static_cast<int>(e.env().observation().measurements.size()); })
      .def_property_readonly("cameras_enabled", [](PyEnv& e) { return e.env().config().cameras.enabled; })
      .def_property_readonly("camera_shape",
                             [](PyEnv& e) {
                               const auto& cams = e.env().config().cameras.rig.cameras;
                               if (!e.env().config().cameras.enabled || cams.empty()) return py::make_tuple(0, 0, 0);
                               return py::make_tuple(cams.size(), cams.front().height, cams.front().width);
                             })
      .def_property_readonly("config_file", [](PyEnv& e) { return e.config().file; })
      .def_property_readonly("name", [](PyEnv& e) { return e.config().name; })
      .def("bev_view", [](py::object self) { return BevView(self.cast<PyEnv&>().env().observation(), self); })
      .def("measurements_view",
           [](py::object self) { return MeasurementsView(self.cast<PyEnv&>().env().observation(), self); })
      .def("cameras_view", [](py::object self) { return CamerasView(self.cast<PyEnv&>().env().observation(), self); })
      .def("ego_speed", [](PyEnv& e) { return e.env().world().ego.speed(); });
}

}  // namespace sd::py_bind
