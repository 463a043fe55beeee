// libFuzzer target: the experiment config reader (LoadExperimentConfig) on arbitrary bytes.
// Seeded from experiments/configs/*.yaml. The reader's documented error is ConfigError; any
// other exception, a crash, a hang or a leak is a finding.
#include <cstddef>
#include <cstdint>

#include "core/config_error.hpp"
#include "experiments/experiment_config.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static sd::fuzz::FuzzInputFile file("fuzz.yaml");
  const std::string& path = file.Write(data, size);
  try {
    sd::LoadExperimentConfig(path);
  } catch (const sd::ConfigError&) {
  }
  return 0;
}
