// Numpy views of an Observation's buffers (bindings.hpp).
#include "bindings/bindings.hpp"

namespace py = pybind11;

namespace sd::py_bind {

py::array BevView(const Observation& obs, py::handle owner) {
  const py::ssize_t c = obs.channels, h = obs.height, w = obs.width;
  return py::array_t<std::uint8_t>({c, h, w}, {h * w, w, py::ssize_t{1}}, obs.bev.data(), owner);
}

py::array MeasurementsView(const Observation& obs, py::handle owner) {
  const auto n = static_cast<py::ssize_t>(obs.measurements.size());
  return py::array_t<float>({n}, {static_cast<py::ssize_t>(sizeof(float))}, obs.measurements.data(), owner);
}

py::array CamerasView(const Observation& obs, py::handle owner) {
  const CameraImages& c = obs.cameras;
  const py::ssize_t n = c.rgb.empty() ? 0 : c.count, h = n ? c.height : 0, w = n ? c.width : 0;
  return py::array_t<std::uint8_t>({n, h, w, py::ssize_t{3}}, {h * w * 3, w * 3, py::ssize_t{3}, py::ssize_t{1}},
                                   c.rgb.data(), owner);
}

}  // namespace sd::py_bind
