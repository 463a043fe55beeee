// MakePerceptionTask for the perception-checkpoint fuzz target only: the metadata reader it
// fuzzes never builds a network, and the real factory would pull every perception model
// (and Ceres) into the clang build. Reaching this stub is a bug of the target: it aborts.
#include <cstdio>
#include <cstdlib>

#include "perception/perception_task_factory.hpp"

namespace sd {

std::unique_ptr<PerceptionTask> MakePerceptionTask(const std::string& model_type, const nlohmann::json&,
                                                   const std::string&) {
  std::fprintf(stderr, "perception_task_stub: MakePerceptionTask(%s) is not linked into this fuzz target\n",
               model_type.c_str());
  std::abort();
}

}  // namespace sd
