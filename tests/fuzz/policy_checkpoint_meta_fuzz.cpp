// libFuzzer target: the PPO checkpoint's metadata (ReadCheckpointMeta, then the input shape
// that LoadPolicyForInference builds the network from). The input is the "meta" JSON text
// of a LibTorch archive; seeded from the metadata of experiments/models/agent_ppo.pt.
// Documented error: ConfigError; once ReadCheckpointMeta accepts, the shape must parse.
#include <cstddef>
#include <cstdint>

#include "core/config_error.hpp"
#include "rl/policy_checkpoint.hpp"
#include "tests/fuzz/checkpoint_archive.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static sd::fuzz::FuzzInputFile file("policy.pt");
  const std::string path = file.dir() + "/policy.pt";
  sd::fuzz::WriteMetaArchive(path, data, size);
  try {
    const sd::PolicyCheckpoint c = sd::ReadCheckpointMeta(path);
    (void)sd::ShapeFromJson(c.meta.at("shape"));
  } catch (const sd::ConfigError&) {
  }
  return 0;
}
