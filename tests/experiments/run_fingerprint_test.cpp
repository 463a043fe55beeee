// RunFingerprint: stable hashes, and the first difference between two runs named.
#include "experiments/run_fingerprint.hpp"

#include <gtest/gtest.h>

namespace sd {
namespace {

TEST(RunFingerprint, StableHashIsFnv1a64) {
  EXPECT_EQ(StableHash(""), "cbf29ce484222325");
  EXPECT_EQ(StableHash("a"), "af63dc4c8601ec8c");
}

TEST(RunFingerprint, TheFirstDifferenceIsNamed) {
  const nlohmann::json a = {{"config", "1"}, {"agent", "autopilot"}, {"agent_hash", ""}, {"version", "0.1"}};
  nlohmann::json b = a;
  EXPECT_EQ(FingerprintDifference(a, b), "");
  b["agent"] = "ppo:x.pt";
  EXPECT_EQ(FingerprintDifference(a, b).rfind("agent ('autopilot' in the folder, 'ppo:x.pt' now)", 0), 0u);
  b = a;
  b["version"] = "0.2";
  EXPECT_EQ(FingerprintDifference(a, b).rfind("version", 0), 0u);
}

}  // namespace
}  // namespace sd
