// Episode files: what is written reads back bit for bit; unfinished, truncated and corrupt
// files are reported and skipped by the reader, never crashed on.
#include <gtest/gtest.h>

#include <fstream>

#include "dataset_test_data.hpp"
#include "perception/dataset/dataset_error.hpp"
#include "perception/dataset/dataset_reader.hpp"
#include "perception/dataset/episode_reader.hpp"

namespace sd {
namespace {

using sd_test::FreshDir;
using sd_test::RandomFrame;
using sd_test::SmallMeta;
namespace fs = std::filesystem;

template <class A>
bool SameBytes(const A& a, const A& b) {
  return sizeof(a) == sizeof(b) && std::memcmp(&a, &b, sizeof(a)) == 0;
}

void ExpectSameFrame(const DatasetFrame& a, const DatasetFrame& b) {
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.jpeg, b.jpeg);
  EXPECT_EQ(a.bev, b.bev);
  EXPECT_TRUE(SameBytes(a.measurements, b.measurements));
  EXPECT_TRUE(SameBytes(a.gnss, b.gnss));
  EXPECT_TRUE(SameBytes(a.imu, b.imu));
  EXPECT_TRUE(SameBytes(a.speed, b.speed));
  EXPECT_TRUE(SameBytes(a.pose, b.pose));
  EXPECT_TRUE(SameBytes(a.velocity, b.velocity));
  EXPECT_EQ(a.target_index, b.target_index);
  EXPECT_TRUE(SameBytes(a.target_gnss, b.target_gnss));
  EXPECT_TRUE(SameBytes(a.target_ego, b.target_ego));
  EXPECT_EQ(a.target_command, b.target_command);
  EXPECT_EQ(a.red_light, b.red_light);
  EXPECT_EQ(a.light_state, b.light_state);
  EXPECT_TRUE(SameBytes(a.light_distance, b.light_distance));
  EXPECT_TRUE(SameBytes(a.weather, b.weather));
  EXPECT_TRUE(SameBytes(a.action, b.action));
  EXPECT_TRUE(SameBytes(a.expert_action, b.expert_action));
  EXPECT_EQ(a.perturbation, b.perturbation);
}

TEST(EpisodeFile, WrittenFramesReadBackBitExactly) {
  const auto dir = FreshDir("roundtrip");
  const std::string path = (dir / "episode_000000.h5").string();
  std::mt19937_64 rng(42);
  std::vector<DatasetFrame> written;
  EpisodeMeta m = SmallMeta(0);
  {
    EpisodeWriterOptions opt;
    opt.small_chunk = 3;  // 7 frames: two full chunks and a partial one
    opt.jpeg_chunk = 64;
    EpisodeWriter w(path, m, opt);
    for (int i = 0; i < 7; ++i) {
      written.push_back(RandomFrame(rng, 100 + i));
      w.Append(written.back());
    }
    EXPECT_FALSE(fs::exists(path)) << "only Finish gives the file its final name";
    EXPECT_TRUE(fs::exists(w.temp_path()));
    m.truncated = true;
    m.end = "truncated";
    w.Finish(m);
    EXPECT_FALSE(fs::exists(w.temp_path()));
  }
  EpisodeReader r(path);
  ASSERT_EQ(r.frames(), 7);
  const EpisodeMeta& got = r.meta();
  EXPECT_EQ(got.town, "town01");
  EXPECT_EQ(got.episode_seed, m.episode_seed);
  EXPECT_EQ(got.route, m.route);
  EXPECT_EQ(got.route_edges, m.route_edges);
  EXPECT_EQ(got.camera_names, m.camera_names);
  EXPECT_EQ(got.config, m.config);
  EXPECT_EQ(got.weather_preset, "WetNoon");
  EXPECT_TRUE(got.truncated);
  EXPECT_EQ(got.end, "truncated");
  EXPECT_EQ(got.target_xy, m.target_xy);
  EXPECT_EQ(got.target_latlon, m.target_latlon);
  EXPECT_EQ(got.waypoints, m.waypoints);
  EXPECT_EQ(got.target_command, m.target_command);
  std::int64_t red = 0;
  for (const auto& f : written) red += f.red_light;
  EXPECT_EQ(got.red_light_frames, red);
  // Random access, out of order.
  for (int i : {6, 0, 3, 5, 1, 4, 2}) {
    DatasetFrame f;
    r.Read(i, f);
    SCOPED_TRACE(i);
    EXPECT_EQ(f.town, "town01");
    EXPECT_EQ(f.episode, 0);
    ExpectSameFrame(written[i], f);
  }
  EXPECT_THROW(
      {
        DatasetFrame f;
        r.Read(7, f);
      },
      DatasetError);
}

TEST(EpisodeFile, SameInputGivesTheSameBytes) {
  const auto dir = FreshDir("reproducible");
  auto write = [&](const std::string& name) {
    std::mt19937_64 rng(9);
    EpisodeMeta m = SmallMeta(0);
    EpisodeWriter w((dir / name).string(), m);
    for (int i = 0; i < 4; ++i) w.Append(RandomFrame(rng, i));
    w.Finish(m);
    std::ifstream in(dir / name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string a = write("a.h5"), b = write("b.h5");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "no modification times or other run-dependent bytes in the file";
}

TEST(EpisodeFile, WriterWithoutFinishLeavesNothingAndAbandonLeavesTheTempFile) {
  const auto dir = FreshDir("unfinished");
  std::mt19937_64 rng(1);
  const std::string path = (dir / "episode_000000.h5").string();
  {
    EpisodeWriter w(path, SmallMeta(0));
    w.Append(RandomFrame(rng, 0));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  {
    EpisodeWriter w(path, SmallMeta(0));
    w.Append(RandomFrame(rng, 0));
    w.Abandon();
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::exists(path + ".tmp"));
}

TEST(EpisodeFile, MismatchedFrameIsRefused) {
  const auto dir = FreshDir("mismatch");
  std::mt19937_64 rng(1);
  EpisodeWriter w((dir / "e.h5").string(), SmallMeta(0));
  DatasetFrame f = RandomFrame(rng, 0);
  f.jpeg.resize(3);
  EXPECT_THROW(w.Append(f), std::invalid_argument);
  f = RandomFrame(rng, 0);
  f.bev.resize(10);
  EXPECT_THROW(w.Append(f), std::invalid_argument);
}

TEST(DatasetFolder, TruncatedCorruptAndUnfinishedFilesAreReportedAndSkipped) {
  const auto dir = FreshDir("damaged");
  sd_test::WriteSmallDataset(dir, 4, 20);
  // Episode 1: cut in half (a crash while copying, a full disk).
  const fs::path e1 = dir / EpisodeFileName(1);
  fs::resize_file(e1, fs::file_size(e1) / 2);
  // Episode 2: garbage over its middle (where the BEV chunks are).
  const fs::path e2 = dir / EpisodeFileName(2);
  {
    std::fstream f(e2, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(e2) / 2));
    const std::string junk(512, '\x5a');
    f.write(junk.data(), junk.size());
  }
  // An unfinished episode left by an interrupted collection.
  std::ofstream(dir / "episode_000004.h5.tmp") << "partial";
  DatasetReader reader(dir.string(), "all", /*quiet=*/true);
  const auto skipped = reader.skipped();
  auto mentions = [&](const std::string& s) {
    for (const auto& k : skipped)
      if (k.find(s) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(mentions("episode_000001.h5")) << "the truncated file is reported";
  EXPECT_TRUE(mentions("episode_000004.h5.tmp")) << "the unfinished file is reported";
  // Episodes 0 and 3 are whole; episode 2 opens (its metadata is intact) or is skipped.
  ASSERT_GE(reader.episodes(), 2);
  EXPECT_EQ(reader.episode_meta(0).episode, 0);
  EXPECT_EQ(reader.episode_meta(reader.episodes() - 1).episode, 3);
  int unreadable = 0;
  for (std::int64_t g = 0; g < reader.size(); ++g) {
    DatasetFrame f;
    try {
      reader.Read(g, f);
    } catch (const DatasetError& e) {
      ++unreadable;
      EXPECT_NE(std::string(e.what()).find("episode_000002.h5"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(unreadable > 0 || mentions("episode_000002.h5")) << "the corruption is detected (checksums)";
  // Splits come from the index.
  DatasetReader val(dir.string(), "validation", true);
  ASSERT_EQ(val.episodes(), 1);
  EXPECT_EQ(val.episode_meta(0).episode, 3);
}

TEST(DatasetFolder, NonDatasetsAreClearErrors) {
  EXPECT_THROW(DatasetReader("/nonexistent/sumodrive", "all", true), DatasetError);
  const auto dir = FreshDir("bad_index");
  std::ofstream(dir / "index.json") << "{not json";
  try {
    DatasetReader r(dir.string(), "all", true);
    FAIL() << "a garbled index must be refused";
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("index.json"), std::string::npos);
  }
  EXPECT_THROW(DatasetReader(dir.string(), "tests", true), DatasetError);
  std::ofstream(dir / "plain.h5") << "hello";
  EXPECT_THROW(EpisodeReader((dir / "plain.h5").string()), DatasetError);
}

}  // namespace
}  // namespace sd
