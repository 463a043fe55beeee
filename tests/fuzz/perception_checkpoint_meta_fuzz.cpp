// libFuzzer target: a perception checkpoint's metadata (ReadPerceptionMeta, then the model
// type and model config that LoadPerceptionModel reads before it builds the network). The
// input is the "meta" JSON text of a LibTorch archive; seeded from experiments/models/*.pt.
// Documented error: ConfigError; once ReadPerceptionMeta accepts, those fields must read.
#include <cstddef>
#include <cstdint>

#include "core/config_error.hpp"
#include "perception/perception_checkpoint.hpp"
#include "tests/fuzz/checkpoint_archive.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static sd::fuzz::FuzzInputFile file("model.pt");
  const std::string path = file.dir() + "/model.pt";
  sd::fuzz::WriteMetaArchive(path, data, size);
  try {
    const nlohmann::json meta = sd::ReadPerceptionMeta(path);
    (void)meta.value("model_type", std::string());
    (void)meta.at("model").value("config", nlohmann::json::object());
  } catch (const sd::ConfigError&) {
  }
  return 0;
}
