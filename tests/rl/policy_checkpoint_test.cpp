// ReadCheckpointMeta on checkpoints whose metadata is malformed: a ConfigError naming the
// file, never nlohmann's own exceptions (found by tests/fuzz/policy_checkpoint_meta_fuzz.cpp).
#include "rl/policy_checkpoint.hpp"

#include <gtest/gtest.h>

#include "core/config_error.hpp"
#include "tests/temp_dir.hpp"

namespace sd {
namespace {

// A LibTorch archive holding only the "meta" string `meta` (as the fuzz target writes it).
std::string ArchiveWithMeta(const std::string& meta) {
  const std::string path = (sd_test::TestTempRootPath() / "policy.pt").string();
  torch::serialize::OutputArchive archive;
  archive.write("meta", c10::IValue(meta));
  archive.save_to(path);
  return path;
}

const char* kGood =
    R"({"format": "sumodrive-ppo", "network": "roach_ppo", "version": 1,
        "shape": {"channels": 15, "height": 192, "width": 192, "measurements": 6, "actions": 2}})";

TEST(PolicyCheckpoint, WellFormedMetadataIsRead) {
  const PolicyCheckpoint c = ReadCheckpointMeta(ArchiveWithMeta(kGood));
  EXPECT_EQ(ShapeFromJson(c.meta.at("shape")).channels, 15);
}

TEST(PolicyCheckpoint, MalformedMetadataIsAConfigErrorNamingTheFile) {
  for (const std::string meta : {
           R"([1, 2])",                                     // not an object
           R"({"format": {"a": 1}})",                       // the fuzzer's find
           R"({"format": "sumodrive-ppo", "network": 7})",  // wrong type
           R"({"format": "sumodrive-ppo", "network": "roach_ppo", "version": "1"})",
           R"({"format": "sumodrive-ppo", "network": "roach_ppo", "version": 1})",  // no shape
           R"({"format": "sumodrive-ppo", "network": "roach_ppo", "version": 1, "shape": [15]})",
           R"({"format": "sumodrive-ppo", "network": "roach_ppo", "version": 1,
               "shape": {"channels": 0, "height": 192, "width": 192, "measurements": 6, "actions": 2}})",
       }) {
    const std::string path = ArchiveWithMeta(meta);
    try {
      ReadCheckpointMeta(path);
      ADD_FAILURE() << "accepted: " << meta;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), path) << meta;
      EXPECT_NE(e.key().find("checkpoint"), std::string::npos) << meta;
    }
  }
}

}  // namespace
}  // namespace sd
