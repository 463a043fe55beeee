// `sumodrive._core`: the C++ side of the Python package (experiments/python/sumodrive/).
// sd::ConfigError becomes sumodrive.ConfigError (a ValueError) carrying the C++ message;
// other C++ errors become RuntimeError.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings/bindings.hpp"
#include "core/config_error.hpp"
#include "experiments/data_dir.hpp"
#include "experiments/run_fingerprint.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "sumodrive's C++ core: DrivingEnv, VecEnv workers, PPO policies";
  py::register_exception<sd::ConfigError>(m, "ConfigError", PyExc_ValueError);
  m.def("data_path", &sd::DataPath, "DataDir()/relative: the towns, configs and models sumodrive ships");
  m.def(
      "stable_hash", [](py::bytes b) { return sd::StableHash(std::string(b)); },
      "FNV-1a 64 of the bytes as 16 hex digits (as the C++ reference runs hash)");
  sd::py_bind::BindEnv(m);
  sd::py_bind::BindVecEnv(m);
  sd::py_bind::BindPolicy(m);
  sd::py_bind::BindReference(m);
}
