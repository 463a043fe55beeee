// The pieces of the `sumodrive._core` module (module.cpp calls each Bind*), and the numpy
// views of an Observation's buffers: arrays over the env's own memory whose base is `owner`
// (the Python object that keeps that memory alive); valid until the env's next step/reset.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "core/infraction.hpp"
#include "rl/observation.hpp"

namespace sd::py_bind {

void BindEnv(pybind11::module_& m);
void BindVecEnv(pybind11::module_& m);
void BindPolicy(pybind11::module_& m);
void BindReference(pybind11::module_& m);

// (channels, height, width) uint8.
pybind11::array BevView(const Observation& obs, pybind11::handle owner);
// (measurements,) float32.
pybind11::array MeasurementsView(const Observation& obs, pybind11::handle owner);
// (cameras, height, width, 3) uint8 RGB; shape (0, 0, 0, 3) when the cameras are off.
pybind11::array CamerasView(const Observation& obs, pybind11::handle owner);

// One event as the dict `info["events"]` holds: type, t (s), x/y (m, map frame), actor,
// value, ego_speed (m/s), on_crossing. E: core's Event or the workers' WorkerEvent.
template <class E>
pybind11::dict EventDict(const E& e) {
  pybind11::dict d;
  d["type"] = EventName(static_cast<EventType>(e.type));
  d["t"] = e.t;
  d["x"] = e.x;
  d["y"] = e.y;
  d["actor"] = e.actor;
  d["value"] = e.value;
  d["ego_speed"] = e.ego_speed;
  d["on_crossing"] = static_cast<bool>(e.on_crossing);
  return d;
}

}  // namespace sd::py_bind
