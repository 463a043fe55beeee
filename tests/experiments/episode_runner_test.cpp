// EpisodeResult's JSON (episodes.jsonl, summary.json, the worker's result line): the captured
// stderr lines and a crash's reason survive the round trip; an episode without them writes
// neither key.
#include "experiments/episode_runner.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace sd {
namespace {

TEST(EpisodeJson, MessagesAndCrashReasonRoundTrip) {
  EpisodeResult r = CrashedEpisode("r1", 3, SIGKILL, {"sumo: Error: last"});
  r.crash_reason = "the SUMO server died (signal 9, Killed)";
  r.messages = {"Warning: one", "Warning: two"};
  const nlohmann::json j = EpisodeToJson(r);
  EXPECT_EQ(j["crash"]["reason"], r.crash_reason);
  EXPECT_EQ(j["messages"].size(), 2u);
  const EpisodeResult back = EpisodeFromJson(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(back.crash_signal, SIGKILL);
  EXPECT_EQ(back.crash_reason, r.crash_reason);
  EXPECT_EQ(back.crash_stderr, r.crash_stderr);
  EXPECT_EQ(back.messages, r.messages);
}

TEST(EpisodeJson, AnEpisodeWithoutMessagesOrCrashHasNeitherKey) {
  EpisodeResult r = CrashedEpisode("r1", 0, SIGKILL, {});
  r.crash_signal = 0;
  r.end = "completed";
  const nlohmann::json j = EpisodeToJson(r);
  EXPECT_FALSE(j.contains("messages"));
  EXPECT_FALSE(j.contains("crash"));
  EXPECT_TRUE(EpisodeFromJson(j).messages.empty());
}

}  // namespace
}  // namespace sd
