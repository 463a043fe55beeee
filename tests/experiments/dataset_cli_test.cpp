// End to end: `sumodrive collect` over three towns into HDF5, `dataset-info` on the result, the
// h5py example of docs/dataset.md on a real episode file (Debian's python3-h5py), and the
// status-2 errors for bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "cli_run.hpp"

namespace {
using namespace sd_test;

fs::path TinyCollectConfig(const fs::path& dir, const std::string& extra = "") {
  return Write(dir / "collect_tiny.yaml",
               "routes: train\n"
               "traffic: {vehicles: 5, pedestrians: 5}\n"
               "cameras:\n"
               "  detail: low\n"
               "  lights: far_side\n"
               "  rig:\n"
               "    front: {yaw_deg: 0, fov_deg: 100, width: 80, height: 40, x: 1.0, z: 1.7}\n"
               "    left: {yaw_deg: 60, fov_deg: 100, width: 80, height: 40, x: 1.0, z: 1.7}\n"
               "    right: {yaw_deg: -60, fov_deg: 100, width: 80, height: 40, x: 1.0, z: 1.7}\n"
               "collect:\n"
               "  towns: [town01, town02, town03]\n"
               "  vehicles: [0, 5]\n"
               "  pedestrians: [0, 5]\n"
               "  max_episode_seconds: 0.9\n" +
                   extra);
}

TEST(DatasetCli, CollectThenDatasetInfoThenH5py) {
  const fs::path dir = TempDir("dataset");
  const fs::path config = TinyCollectConfig(dir);
  const fs::path out = dir / "ds";
  const RunResult c = Sumodrive("collect --config " + config.string() + " --out " + out.string() + " --frames 30");
  ASSERT_EQ(c.status, 0) << c.output;
  EXPECT_NE(c.output.find("frames/s"), std::string::npos) << "progress on stderr: " << c.output;
  EXPECT_NE(c.output.find("\"frames\": 30"), std::string::npos) << c.output;
  for (int e = 0; e < 3; ++e) EXPECT_TRUE(fs::exists(out / ("episode_00000" + std::to_string(e) + ".h5")));

  const RunResult info = Sumodrive("dataset-info " + out.string() + " --json --samples 2");
  ASSERT_EQ(info.status, 0) << info.output;
  const auto j = nlohmann::json::parse(info.output.substr(info.output.find('{')));
  EXPECT_EQ(j["frames"], 30);
  EXPECT_EQ(j["episodes"], 3);
  for (const char* town : {"town01", "town02", "town03"}) EXPECT_EQ(j["towns"][town]["frames"], 10) << town;
  EXPECT_GT(j["pixel_fraction"]["road"].get<double>(), 0.05);
  EXPECT_TRUE(j["skipped"].empty());
  const fs::path sheet = j["sample_sheet"].get<std::string>();
  ASSERT_TRUE(fs::exists(sheet));
  std::ifstream png(sheet, std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  const RunResult text = Sumodrive("dataset-info " + out.string() + " --samples 1 --verify");
  ASSERT_EQ(text.status, 0) << text.output;
  EXPECT_NE(text.output.find("red-light frames"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("verify: 30 frames read in full, 0 unreadable"), std::string::npos) << text.output;

  // The h5py example of docs/dataset.md, as written there.
  if (std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-h5py is not installed (scripts/bootstrap installs it); skipping the docs example";
  std::ifstream doc(std::string(SD_SOURCE_DIR) + "/docs/dataset.md");
  const std::string md((std::istreambuf_iterator<char>(doc)), {});
  const auto start = md.find("```python\n");
  ASSERT_NE(start, std::string::npos);
  const auto end = md.find("```", start + 10);
  const fs::path script = Write(dir / "read_frame.py", md.substr(start + 10, end - start - 10));
  const std::string cmd = "/usr/bin/python3 " + script.string() + " " + (out / "episode_000001.h5").string() + " 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  std::string py;
  char buf[512];
  while (std::fgets(buf, sizeof(buf), p)) py += buf;
  EXPECT_EQ(pclose(p), 0) << py;
  EXPECT_NE(py.find("town02"), std::string::npos) << py;
  EXPECT_NE(py.find("frame 0 of 10"), std::string::npos) << py;
}

TEST(DatasetCli, BadInputExitsTwoWithTheReason) {
  const fs::path dir = TempDir("dataset_bad");
  const fs::path config = TinyCollectConfig(dir);
  const fs::path out = dir / "ds";
  ASSERT_EQ(Sumodrive("collect --quiet --config " + config.string() + " --out " + out.string() + " --frames 2").status,
            0);
  const RunResult again = Sumodrive("collect --config " + config.string() + " --out " + out.string() + " --frames 2");
  EXPECT_EQ(again.status, 2) << again.output;
  EXPECT_NE(again.output.find("--resume"), std::string::npos) << again.output;
  const RunResult seed =
      Sumodrive("collect --resume --seed 4 --config " + config.string() + " --out " + out.string() + " --frames 4");
  EXPECT_EQ(seed.status, 2) << seed.output;
  EXPECT_NE(seed.output.find("seed 0"), std::string::npos) << seed.output;
  const fs::path typo = TinyCollectConfig(dir, "  jpg_quality: 80\n");
  const RunResult key = Sumodrive("collect --config " + typo.string() + " --out " + (dir / "x").string());
  EXPECT_EQ(key.status, 2) << key.output;
  EXPECT_NE(key.output.find("collect.jpg_quality"), std::string::npos) << key.output;
  const fs::path bad_range = TinyCollectConfig(dir, "  perturbation: {steer: [0.5, 0.1]}\n");
  const RunResult range = Sumodrive("collect --config " + bad_range.string() + " --out " + (dir / "y").string());
  EXPECT_EQ(range.status, 2) << range.output;
  EXPECT_NE(range.output.find("collect.perturbation.steer"), std::string::npos) << range.output;
  const RunResult both =
      Sumodrive("collect --config " + config.string() + " --out " + (dir / "z").string() + " --frames 5 --hours 1");
  EXPECT_EQ(both.status, 2) << both.output;
  Write(dir / "a_file", "x");
  TinyCollectConfig(dir);  // the good config again (the cases above overwrote it)
  const RunResult unwritable =
      Sumodrive("collect --config " + config.string() + " --out " + (dir / "a_file").string() + " --frames 2");
  EXPECT_EQ(unwritable.status, 2) << unwritable.output;
  EXPECT_NE(unwritable.output.find("a_file"), std::string::npos) << unwritable.output;
  const RunResult missing = Sumodrive("dataset-info " + (dir / "nothing").string());
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("nothing"), std::string::npos) << missing.output;
  EXPECT_EQ(Sumodrive("collect --help").status, 0);
  EXPECT_EQ(Sumodrive("dataset-info --help").status, 0);
}

}  // namespace
