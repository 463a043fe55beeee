// libFuzzer target: the routes reader (ReadRouteFile, a town's routes.yaml) on arbitrary
// bytes. Seeded from networks/*/routes.yaml. Documented error: ConfigError.
#include <cstddef>
#include <cstdint>

#include "core/config_error.hpp"
#include "experiments/route_set.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static sd::fuzz::FuzzInputFile file("routes.yaml");
  const std::string& path = file.Write(data, size);
  try {
    sd::ReadRouteFile(path);
  } catch (const sd::ConfigError&) {
  }
  return 0;
}
