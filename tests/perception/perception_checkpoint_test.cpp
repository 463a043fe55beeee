// ReadPerceptionMeta on checkpoints whose metadata is malformed: a ConfigError naming the
// file, never nlohmann's own exceptions (found by tests/fuzz/perception_checkpoint_meta_fuzz.cpp).
#include "perception/perception_checkpoint.hpp"

#include <gtest/gtest.h>

#include "core/config_error.hpp"
#include "tests/temp_dir.hpp"

namespace sd {
namespace {

// A LibTorch archive holding only the "meta" string `meta` (as the fuzz target writes it).
std::string ArchiveWithMeta(const std::string& meta) {
  const std::string path = (sd_test::TestTempRootPath() / "model.pt").string();
  torch::serialize::OutputArchive archive;
  archive.write("meta", c10::IValue(meta));
  archive.save_to(path);
  return path;
}

TEST(PerceptionCheckpoint, WellFormedMetadataIsRead) {
  const auto meta = ReadPerceptionMeta(
      ArchiveWithMeta(R"({"format": "sumodrive-perception", "version": 1, "model_type": "stop", "model": {}})"));
  EXPECT_EQ(meta.at("model_type"), "stop");
}

TEST(PerceptionCheckpoint, MalformedMetadataIsAConfigErrorNamingTheFile) {
  for (const std::string meta : {
           R"([1, 2])",         // not an object
           R"({"format": 5})",  // wrong type
           R"({"format": "sumodrive-perception", "version": "1"})",
           R"({"format": "sumodrive-perception", "version": 1, "model": {}})",  // no model_type
           R"({"format": "sumodrive-perception", "version": 1, "model_type": "bev", "model": 3})",
           R"({"format": "sumodrive-perception", "version": 1, "model_type": ["bev"], "model": {}})",
       }) {
    const std::string path = ArchiveWithMeta(meta);
    try {
      ReadPerceptionMeta(path);
      ADD_FAILURE() << "accepted: " << meta;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), path) << meta;
    }
  }
}

}  // namespace
}  // namespace sd
