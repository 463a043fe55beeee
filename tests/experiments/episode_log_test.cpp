#include "experiments/episode_log.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "core/config_error.hpp"
#include "temp_folder.hpp"

namespace sd {
namespace {
using nlohmann::json;

std::string ReadText(const std::string& file) {
  std::ifstream in(file);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

TEST(EpisodeLog, AppendedEpisodesReadBackInOrderAfterTheHeader) {
  sd_test::TempFolder d("episode_log");
  const std::string path = (d.path() / "episodes.jsonl").string();
  {
    EpisodeLog log(path);
    log.Start({{"fingerprint", {{"config", "abc"}}}}, {json{{"route", "r0"}}});
    log.Append({{"route", "r1"}, {"seed", 3}});
    log.Append({{"route", "r2"}, {"seed", 4}});
  }
  const EpisodeLogContents c = EpisodeLog::Read(path);
  EXPECT_EQ(c.header["fingerprint"]["config"], "abc");
  ASSERT_EQ(c.episodes.size(), 3u);
  EXPECT_EQ(c.episodes[0]["route"], "r0");
  EXPECT_EQ(c.episodes[2]["seed"], 4);
  EXPECT_FALSE(c.torn_tail);
  // One line each, so appending never rewrites what is there.
  const std::string text = ReadText(path);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 4);
}

TEST(EpisodeLog, StartReplacesWhatWasThere) {
  sd_test::TempFolder d("episode_log_start");
  const std::string path = (d.path() / "episodes.jsonl").string();
  EpisodeLog log(path);
  log.Start({{"n", 1}}, {json{{"route", "a"}}, json{{"route", "b"}}});
  log.Start({{"n", 2}}, {});
  log.Append({{"route", "c"}});
  const EpisodeLogContents c = EpisodeLog::Read(path);
  EXPECT_EQ(c.header["n"], 2);
  ASSERT_EQ(c.episodes.size(), 1u);
  EXPECT_EQ(c.episodes[0]["route"], "c");
}

TEST(EpisodeLog, ATornLastLineIsIgnored) {
  sd_test::TempFolder d("episode_log_torn");
  const std::string path = (d.path() / "episodes.jsonl").string();
  std::ofstream(path) << "{\"header\": {}}\n{\"route\": \"a\"}\n{\"route\": \"b\", \"se";
  const EpisodeLogContents c = EpisodeLog::Read(path);
  ASSERT_EQ(c.episodes.size(), 1u);
  EXPECT_EQ(c.episodes[0]["route"], "a");
  EXPECT_TRUE(c.torn_tail);
}

TEST(EpisodeLog, ABadLineBeforeTheLastIsRefusedNamingFileAndLine) {
  sd_test::TempFolder d("episode_log_bad");
  const std::string path = (d.path() / "episodes.jsonl").string();
  std::ofstream(path) << "{\"header\": {}}\n{\"route\": \nx\n{\"route\": \"b\"}\n";
  try {
    EpisodeLog::Read(path);
    FAIL() << "a garbled line was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), "line 2");
  }
  std::ofstream(path) << "{\"route\": \"a\"}\n";
  EXPECT_THROW(EpisodeLog::Read(path), ConfigError);  // no header
}

}  // namespace
}  // namespace sd
