// StudyFingerprint: equal for the same resolved study, different when a value, an agent or a
// seed differs (what --resume compares before it reuses a study folder).
#include "experiments/study_fingerprint.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "study_test_dir.hpp"

namespace {
namespace fs = std::filesystem;

class StudyFingerprintTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = sd_test::StudyTempDir("fingerprint"); }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Of(const std::string& body) {
    const fs::path f = dir_ / ("s" + std::to_string(n_++) + ".yaml");
    std::ofstream(f) << "base: " << SD_SOURCE_DIR << "/experiments/configs/smoke.yaml\n" << body;
    const sd::StudyConfig s = sd::LoadStudyConfig(f.string());
    return sd::StudyFingerprint(s, sd::PrepareStudyCells(s));
  }
  fs::path dir_;
  int n_ = 0;
};

TEST_F(StudyFingerprintTest, SameStudySameHashAnyChangeAnotherHash) {
  const std::string base = "axes:\n  traffic.yellow_scale: [1.0, 0.5]\n";
  const std::string a = Of(base);
  EXPECT_EQ(a.size(), 16u);
  EXPECT_EQ(Of(base), a) << "another file with the same content is the same study";
  EXPECT_NE(Of("axes:\n  traffic.yellow_scale: [1.0, 0.25]\n"), a);
  EXPECT_NE(Of(base + "seeds: [1]\n"), a);
  EXPECT_NE(Of(base + "set: {traffic.vehicles: 10}\n"), a);
  EXPECT_NE(Of(base + "agents: [ppo:" + std::string(SD_SOURCE_DIR) + "/experiments/models/agent_ppo.pt]\n"), a);
}

}  // namespace
