#include "experiments/mpi_gradient_sync.hpp"

#include <chrono>
#include <string>
#include <vector>

#include "core/runtime_failure.hpp"

namespace sd {

void MpiGradientSync::AllReduceSum(std::span<float> values) {
  const auto t0 = std::chrono::steady_clock::now();
  world_.AllReduceSum(values);
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++reductions_;
  floats_ = values.size();
}

void MpiGradientSync::AllReduceSum(std::span<double> values) { world_.AllReduceSum(values); }

double MpiGradientSync::MinOverRanks(double value) {
  world_.AllReduceMin(std::span<double>(&value, 1));
  return value;
}

void MpiGradientSync::CheckSame(std::uint64_t hash) {
  const std::vector<std::string> all = world_.AllGather(std::to_string(hash));
  for (const std::string& h : all)
    if (h != all[0]) {
      std::string list;
      for (std::size_t r = 0; r < all.size(); ++r)
        list += (r ? ", rank " : "rank ") + std::to_string(r) + ": " + all[r];
      throw RuntimeFailure("DD-PPO: the parameters differ between ranks after an update (" + list +
                           "); the ranks no longer train one policy");
    }
}

}  // namespace sd
