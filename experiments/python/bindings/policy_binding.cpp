// Python bindings of a PPO checkpoint (`sumodrive._core.Policy`, sumodrive.load_policy): the
// policy a checkpoint describes, called on observations (one or a batch) for its
// deterministic action (the Beta mode mapped to [-1, 1], as `batch --agent ppo:CKPT` drives).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <torch/torch.h>

#include <filesystem>
#include <string>

#include "bindings/bindings.hpp"
#include "core/config_error.hpp"
#include "rl/policy_checkpoint.hpp"
#include "rl/policy_network.hpp"

namespace py = pybind11;

namespace sd::py_bind {
namespace {

// One loaded checkpoint on the CPU.
struct Policy {
  explicit Policy(const std::string& path) : file(path) {
    if (!std::filesystem::is_regular_file(path))
      throw ConfigError(path, "checkpoint", "no such file", "pass the path of a .pt written by sumodrive train");
    net = LoadPolicyForInference(path, torch::kCPU, &ckpt);
  }
  std::string file;
  RoachPolicy net{nullptr};
  PolicyCheckpoint ckpt;
};

using U8 = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;
using F32 = py::array_t<float, py::array::c_style | py::array::forcecast>;

void CheckShape(const Policy& p, const U8& bev, const F32& m, bool batched) {
  const PolicyShape& s = p.net->shape();
  const int b = batched ? 1 : 0;
  const bool ok = bev.ndim() == 3 + b && m.ndim() == 1 + b && bev.shape(b) == s.channels &&
                  bev.shape(b + 1) == s.height && bev.shape(b + 2) == s.width && m.shape(b) == s.measurements &&
                  (!batched || bev.shape(0) == m.shape(0));
  if (!ok)
    throw ConfigError(
        p.file, "observation",
        "was trained for " + s.Describe() + " (bev, measurements" + (batched ? " with a batch axis)" : ")"),
        "make the env with the checkpoint's observation settings (policy.observation)");
}

// (2,) for one observation, (N, 2) for a batch.
py::array Act(Policy& p, U8 bev, F32 m) {
  const bool batched = bev.ndim() == 4;
  CheckShape(p, bev, m, batched);
  const long n = batched ? static_cast<long>(bev.shape(0)) : 1;
  const PolicyShape& s = p.net->shape();
  torch::Tensor a;
  {
    py::gil_scoped_release release;
    torch::NoGradGuard no_grad;
    const torch::Tensor tb =
        torch::from_blob(const_cast<std::uint8_t*>(bev.data()), {n, s.channels, s.height, s.width}, torch::kUInt8);
    const torch::Tensor tm = torch::from_blob(const_cast<float*>(m.data()), {n, s.measurements}, torch::kFloat32);
    a = (p.net->Forward(tb, tm).dist.Mode() * 2 - 1).to(torch::kFloat32).contiguous();
  }
  py::array_t<float> out(std::vector<py::ssize_t>{n, 2});
  std::memcpy(out.mutable_data(), a.data_ptr<float>(), static_cast<std::size_t>(n) * 2 * sizeof(float));
  if (!batched) out = out.reshape({2});
  return out;
}

}  // namespace

void BindPolicy(py::module_& m) {
  py::class_<Policy>(m, "Policy", "A PPO checkpoint's policy, called on observations")
      .def(py::init<const std::string&>(), py::arg("checkpoint"))
      .def("__call__", &Act, py::arg("bev"), py::arg("measurements"))
      .def_property_readonly("meta_json", [](const Policy& p) { return p.ckpt.meta.dump(); })
      .def_property_readonly("file", [](const Policy& p) { return p.file; });
}

}  // namespace sd::py_bind
