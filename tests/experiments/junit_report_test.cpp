// The JUnit report of a batch: a test case per episode, a crashed episode an error with its
// stderr, a missed per-episode bound a failure, the aggregate a test case of its own; text
// escaped for XML.
#include "experiments/junit_report.hpp"

#include <gtest/gtest.h>

namespace sd {
namespace {
using nlohmann::json;

json Episode(const std::string& route, double rc, int collisions) {
  return {{"route", route},          {"seed", 0},
          {"driving_score", rc},     {"route_completion", rc},
          {"infraction_score", 1.0}, {"infractions", {{"collision_vehicle", collisions}, {"red_light", 0}}},
          {"end", "completed"},      {"sim_seconds", 10.0},
          {"wall_seconds", 1.5}};
}

json Summary() {
  json crashed = Episode("r<3>", 0, 0);
  crashed["crash"] = {
      {"signal", "SIGSEGV"}, {"signal_number", 11}, {"last_stderr", {"Assertion `false' failed & died"}}};
  return {{"config", "ci&smoke"},
          {"episodes", {Episode("r1", 1.0, 0), Episode("r2", 0.4, 2), crashed}},
          {"aggregate", {{"driving_score", {{"mean", 0.47}, {"std", 0}}}}}};
}

ExpectBound Bound(const std::string& metric, bool has_min, double min, bool has_max, double max) {
  ExpectBound b;
  b.metric = metric;
  b.has_min = has_min, b.min = min, b.has_max = has_max, b.max = max;
  return b;
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(JunitReport, EpisodesAreCasesMissesFailuresCrashesErrors) {
  const std::string x =
      JunitXml(Summary(), {Bound("driving_score", true, 0.9, false, 1)},
               {Bound("collisions", false, 0, true, 0), Bound("route_completion", true, 1, false, 1)});
  EXPECT_EQ(Count(x, "<testcase "), 4);  // 3 episodes + aggregate
  EXPECT_NE(x.find("<testsuite name=\"ci&amp;smoke\" tests=\"4\" failures=\"2\" errors=\"1\""), std::string::npos) << x;
  EXPECT_NE(x.find("name=\"r2 seed 0\""), std::string::npos);
  EXPECT_NE(x.find("collisions 2 is outside [-, 0]; route_completion 0.4 is outside [1, -]"), std::string::npos) << x;
  EXPECT_NE(x.find("name=\"r&lt;3&gt; seed 0\""), std::string::npos) << x;
  EXPECT_NE(x.find("<error type=\"crashed\" message=\"the episode&apos;s process died by SIGSEGV\"/>"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<system-err>Assertion `false&apos; failed &amp; died\n</system-err>"), std::string::npos) << x;
  EXPECT_NE(x.find("driving_score mean 0.470 is outside"), std::string::npos) << x;  // the aggregate case
}

TEST(JunitReport, NoBoundsNoFailures) {
  const std::string x = JunitXml(Summary(), {}, {});
  EXPECT_NE(x.find("failures=\"0\" errors=\"1\""), std::string::npos) << x;  // the crash stays an error
  EXPECT_EQ(Count(x, "<failure"), 0);
}

// Each episode's captured stderr lines (SUMO's warnings) go into its <system-out>, escaped;
// an episode without any has only its scores there.
TEST(JunitReport, SumoWarningsAreTheEpisodesSystemOut) {
  json s = Summary();
  s["episodes"][0]["messages"] = {"Warning: Vehicle 'v<1>' & 'ego' collide; time=12.00.",
                                  std::string("Warning: control \x01"
                                              "char")};
  const std::string x = JunitXml(s, {}, {});
  const std::size_t r1 = x.find("name=\"r1 seed 0\"");
  const std::size_t r2 = x.find("name=\"r2 seed 0\"");
  ASSERT_NE(r1, std::string::npos);
  ASSERT_NE(r2, std::string::npos);
  const std::size_t out = x.find("<system-out>", r1);
  const std::size_t end = x.find("</system-out>", out);
  ASSERT_LT(end, r2) << x;
  const std::string text = x.substr(out, end - out);
  EXPECT_NE(text.find("DS 1.000"), std::string::npos) << text;
  EXPECT_NE(text.find("\nWarning: Vehicle &apos;v&lt;1&gt;&apos; &amp; &apos;ego&apos; collide; time=12.00.\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("Warning: control char"), std::string::npos) << text;  // no control character in XML
  const std::size_t out2 = x.find("<system-out>", r2);
  EXPECT_EQ(x.substr(out2, x.find("</system-out>", out2) - out2).find("Warning"), std::string::npos);
}

// A crash whose reason is known (the libtraci SUMO server died) says so in the error.
TEST(JunitReport, CrashReasonIsTheErrorMessage) {
  json s = Summary();
  s["episodes"][2]["crash"]["reason"] = "the SUMO server died (signal 9, Killed)";
  const std::string x = JunitXml(s, {}, {});
  EXPECT_NE(x.find("<error type=\"crashed\" message=\"the SUMO server died (signal 9, Killed)\"/>"), std::string::npos)
      << x;
}

}  // namespace
}  // namespace sd
