// libFuzzer target: the dataset index reader (DatasetIndex::Load, a dataset's index.json)
// on arbitrary bytes, then the totals a reader lists. Seeded from tests/fuzz/seeds/
// dataset_index (written by DatasetIndex::ToJson). Documented error: DatasetError.
#include <cstddef>
#include <cstdint>

#include "perception/dataset/dataset_error.hpp"
#include "perception/dataset/dataset_index.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static sd::fuzz::FuzzInputFile file("index.json");
  const std::string& path = file.Write(data, size);
  try {
    const sd::DatasetIndex index = sd::DatasetIndex::Load(path);
    (void)index.frames_of("train");
    (void)index.ToJson().dump();
  } catch (const sd::DatasetError&) {
  }
  return 0;
}
