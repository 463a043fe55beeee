// libFuzzer target: the SUMO network reader (ReadSumoNet, .net.xml into RoadMap) on
// arbitrary bytes. Seeded from networks/*/*.net.xml. Documented error: ConfigError.
#include <cstddef>
#include <cstdint>

#include "core/config_error.hpp"
#include "sumo_bridge/net_reader.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static sd::fuzz::FuzzInputFile file("fuzz.net.xml");
  const std::string& path = file.Write(data, size);
  try {
    sd::ReadSumoNet(path);
  } catch (const sd::ConfigError&) {
  }
  return 0;
}
