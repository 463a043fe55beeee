// End-to-end tests of the sumodrive program: the real stack (libsumo, BEV, autopilot) on
// the bundled town01, and the exit statuses and messages of bad input.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.hpp"
#include "tests/shared_data.hpp"

namespace {
namespace fs = std::filesystem;

using sd_test::RunResult;
using sd_test::SharedFile;
using sd_test::Sumodrive;
using sd_test::TempDir;
using sd_test::Write;

const std::string kSource = SD_SOURCE_DIR;

TEST(Cli, SmokeScenarioDrivesWithoutCollision) {
  const fs::path out = TempDir("smoke");
  const RunResult r = Sumodrive("batch --config " + kSource + "/experiments/configs/smoke.yaml --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  ASSERT_EQ(s["episodes"].size(), 2u);
  EXPECT_GE(s["aggregate"]["driving_score"]["mean"].get<double>(), 0.9);
  for (const auto& e : s["episodes"]) {
    EXPECT_EQ(e["infractions"]["collision_vehicle"].get<int>(), 0) << e.dump();
    EXPECT_EQ(e["infractions"]["collision_pedestrian"].get<int>(), 0) << e.dump();
    EXPECT_EQ(e["end"], "completed");
    for (const char* k : {"route", "seed", "driving_score", "route_completion", "infraction_score", "events",
                          "sim_seconds", "sumo_seconds", "steps"})
      EXPECT_TRUE(e.contains(k)) << k;
    EXPECT_NEAR(e["sumo_seconds"].get<double>(), e["steps"].get<long>() * 0.1, 1e-6) << e.dump();
  }
  for (const char* k : {"config", "agent", "run", "aggregate", "per_seed"}) EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_TRUE(s["run"].contains("git"));
  EXPECT_TRUE(fs::exists(out / "summary.md"));
  // Progress went to stderr, one line per episode.
  EXPECT_NE(r.output.find("[2/2]"), std::string::npos) << r.output;

  // --resume finds both episodes done and runs nothing.
  const RunResult again =
      Sumodrive("batch --resume --config " + kSource + "/experiments/configs/smoke.yaml --out " + out.string());
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(again.output.find("[1/2]"), std::string::npos) << again.output;
  std::ifstream in2(out / "summary.json");
  EXPECT_EQ(nlohmann::json::parse(in2)["episodes"].size(), 2u);
}

// dt reaches SUMO: at 0.05 s SUMO's own clock and the env's both read steps x 0.05, and the
// smoke scenario (on its shorter route) still meets its expect: bound.
TEST(Cli, SmokeScenarioAtAShorterTickRunsSumoAtThatTick) {
  const fs::path d = TempDir("smoke_dt");
  std::ifstream in(kSource + "/experiments/configs/smoke.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  // Its shorter route only (town01_test_00 is 1836 ticks at 0.1 s, 3672 at 0.05 s).
  const std::string routes = "routes: [town01_test_00, town01_test_01]";
  const std::size_t at = text.find(routes);
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, routes.size(), "routes: [town01_test_01]");
  const fs::path cfg = Write(d / "smoke_dt.yaml", text + "dt: 0.05\n");
  const RunResult r = Sumodrive("batch --quiet --config " + cfg.string() + " --out " + (d / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream sin(d / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(sin);
  ASSERT_EQ(s["episodes"].size(), 1u);
  for (const auto& e : s["episodes"]) {
    const double want = e["steps"].get<long>() * 0.05;
    EXPECT_NEAR(e["sim_seconds"].get<double>(), want, 1e-6) << e.dump();
    EXPECT_NEAR(e["sumo_seconds"].get<double>(), want, 1e-6) << e.dump();
    EXPECT_EQ(e["end"], "completed") << e.dump();
  }
}

TEST(Cli, UnknownObservationSourceExitsTwoNamingFileAndKey) {
  const fs::path d = TempDir("obs_source");
  const fs::path cfg = Write(d / "psychic.yaml", "network: town01\nobservation: {road: bogus}\n");
  const RunResult r = Sumodrive("batch --config " + cfg.string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("psychic.yaml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("observation.road"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("gt, predicted, off"), std::string::npos) << r.output;
}

// --resume into a folder made with another config or agent exits 2 saying what differs, and
// relabels nothing.
TEST(Cli, ResumeRefusesARunMadeWithAnotherConfigOrAgent) {
  const fs::path d = TempDir("resume_mix");
  const std::string base = "scenario: {network: town01, routes: [town01_test_05]}\nseeds: [0]\n";
  const fs::path cfg = Write(d / "c.yaml", base + "traffic: {vehicles: 5, pedestrians: 5}\n");
  const std::string out = " --out " + (d / "out").string();
  RunResult r = Sumodrive("batch --quiet --config " + cfg.string() + out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(d / "out" / "summary.json");
  const nlohmann::json before = nlohmann::json::parse(in);
  EXPECT_TRUE(before.contains("fingerprint"));
  Write(d / "c.yaml", base + "traffic: {vehicles: 6, pedestrians: 5}\n");  // same name, other config
  r = Sumodrive("batch --quiet --resume --config " + cfg.string() + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("summary.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("another config"), std::string::npos) << r.output;
  Write(d / "c.yaml", base + "traffic: {vehicles: 5, pedestrians: 5}\n");
  r = Sumodrive("batch --quiet --resume --config " + cfg.string() + out + " --agent ppo:" + kSource +
                "/experiments/models/agent_ppo.pt");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("another agent"), std::string::npos) << r.output;
  r = Sumodrive("batch --quiet --resume --config " + cfg.string() + out);  // the same run resumes
  EXPECT_EQ(r.status, 0) << r.output;
  std::ifstream again(d / "out" / "summary.json");
  EXPECT_EQ(nlohmann::json::parse(again)["episodes"], before["episodes"]);
}

TEST(Cli, MissedExpectBoundExitsOne) {
  const fs::path d = TempDir("expect");
  const fs::path cfg = Write(d / "c.yaml", "network: " + kSource +
                                               "/networks/town01/town01.net.xml\n"
                                               "routes: [town01_test_05]\ntraffic: {vehicles: 5, pedestrians: 5}\n"
                                               "expect:\n  route_completion: {max: 0.1}\n");
  const RunResult r = Sumodrive("batch --config " + cfg.string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("route_completion"), std::string::npos) << r.output;
}

// A per-episode bound an episode misses exits 1, and --junit writes a report a JUnit-reading
// tool (Debian's python3-junitparser) reads: one test case per episode plus the aggregate,
// the missed bound a failure.
TEST(Cli, JunitReportMarksAMissedPerEpisodeBoundAsAFailure) {
  const fs::path d = TempDir("junit");
  const fs::path cfg = Write(d / "c.yaml", "network: " + kSource +
                                               "/networks/town01/town01.net.xml\n"
                                               "routes: [town01_test_05]\ntraffic: {vehicles: 5, pedestrians: 5}\n"
                                               "expect:\n  driving_score: {min: 0.5}\n"
                                               "  episode: {route_completion: {max: 0.1}, collisions: {max: 0}}\n");
  const fs::path xml = d / "report.xml";
  const RunResult r =
      Sumodrive("batch --config " + cfg.string() + " --out " + (d / "out").string() + " --junit " + xml.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("town01_test_05 seed 0: route_completion"), std::string::npos) << r.output;
  const RunResult read = sd_test::Shell(
      "/usr/bin/python3 -c \"import junitparser, sys\n"
      "x = junitparser.JUnitXml.fromfile(sys.argv[1])\n"
      "for s in x:\n"
      "    print('suite', s.name, s.tests, s.failures, s.errors)\n"
      "    for c in s:\n"
      "        print('case', c.name, 'failed' if any(isinstance(r, junitparser.Failure) for r in c.result) else "
      "'passed')\n\" " +
      xml.string());
  ASSERT_EQ(read.status, 0) << read.output;
  EXPECT_NE(read.output.find("suite c 2 1 0"), std::string::npos) << read.output;
  EXPECT_NE(read.output.find("case town01_test_05 seed 0 failed"), std::string::npos) << read.output;
  EXPECT_NE(read.output.find("case aggregate passed"), std::string::npos) << read.output;
}

TEST(Cli, MissingNetworkExitsTwoNamingIt) {
  const fs::path d = TempDir("missing");
  const fs::path cfg = Write(d / "c.yaml", "network: nowhere/none.net.xml\n");
  const RunResult r = Sumodrive("batch --config " + cfg.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("none.net.xml"), std::string::npos) << r.output;
}

TEST(Cli, GarbledNetworkExitsTwoNamingIt) {
  const fs::path d = TempDir("garbled");
  Write(d / "bad.net.xml", "<net version=\"1.9\"><edge id=\"a\"><lane id=");
  const fs::path cfg = Write(d / "c.yaml", "network: bad.net.xml\nrandom_routes: {count: 1}\n");
  const RunResult r = Sumodrive("batch --config " + cfg.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("bad.net.xml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("XML"), std::string::npos) << r.output;
}

TEST(Cli, UnknownConfigKeyExitsTwoNamingIt) {
  const fs::path d = TempDir("unknown");
  const fs::path cfg = Write(d / "c.yaml", "network: town01\ntraffic:\n  vehicles: 3\n  vehicels_typo: 4\n");
  const RunResult r = Sumodrive("batch --config " + cfg.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("traffic.vehicels_typo"), std::string::npos) << r.output;
}

TEST(Cli, DisconnectedRouteExitsTwoNamingTheEdges) {
  const fs::path d = TempDir("disconnected");
  Write(d / "routes.yaml", "routes:\n  - id: broken\n    split: test\n    edges: [A0B0, C2C1]\n");
  const fs::path cfg = Write(d / "c.yaml", "network: town01\nroutes_file: routes.yaml\n");
  const RunResult r = Sumodrive("batch --config " + cfg.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("A0B0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("C2C1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("do not connect"), std::string::npos) << r.output;
}

TEST(Cli, WrongFlagsExitTwoAndHelpExitsZero) {
  EXPECT_EQ(Sumodrive("batch --no-such-flag").status, 2);
  EXPECT_EQ(Sumodrive("frobnicate").status, 2);
  EXPECT_EQ(Sumodrive("batch --config " + kSource + "/experiments/configs/smoke.yaml --seeds 0,x").status, 2);
  EXPECT_EQ(Sumodrive("batch --config " + kSource + "/experiments/configs/smoke.yaml --seeds 0,0").status, 2);
  for (const char* sub : {"batch", "bench", "render-bev"}) {
    const RunResult h = Sumodrive(std::string(sub) + " --help");
    EXPECT_EQ(h.status, 0) << sub;
    EXPECT_NE(h.output.find("--config"), std::string::npos) << sub;
  }
}

// The top-level --help documents the exit statuses (DESIGN.md's contract).
TEST(Cli, HelpListsTheExitStatuses) {
  const RunResult h = Sumodrive("--help");
  EXPECT_EQ(h.status, 0) << h.output;
  for (const char* s : {"Exit status", "0 ok", "1 a missed `expect:`", "2 bad input", "3 a runtime failure",
                        "130, 143 stopped by SIGINT, SIGTERM"})
    EXPECT_NE(h.output.find(s), std::string::npos) << s << "\n" << h.output;
}

// A runtime failure is not bad input: a SUMO server that cannot start (no `sumo` on PATH for the
// libtraci backend) exits 3, naming the server.
TEST(Cli, SumoServerThatNeverListensExitsThree) {
  const fs::path d = TempDir("no_sumo");
  const fs::path cfg = Write(d / "c.yaml",
                             "network: town01\nroutes: [town01_test_05]\nseeds: [0]\n"
                             "traffic: {vehicles: 2, pedestrians: 0, backend: libtraci}\n");
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", (d / "empty").c_str(), 1);
  const RunResult r = Sumodrive("batch --quiet --config " + cfg.string() + " --out " + (d / "out").string());
  setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("sumo server"), std::string::npos) << r.output;
}

TEST(Cli, BenchPrintsStepsPerSecond) {
  const RunResult r = Sumodrive("bench --config " + kSource + "/experiments/configs/smoke.yaml --steps 200 --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  EXPECT_GT(j["steps_per_second"]["privileged_env"].get<double>(), 0.0);
  EXPECT_GT(j["steps_per_second"]["traffic_only"].get<double>(), 0.0);
  EXPECT_GT(j["peak_rss_mb"].get<double>(), 0.0);
  EXPECT_GE(j["cores"].get<int>(), 1);
}

TEST(Cli, RenderBevWritesFramesAndVideo) {
  const fs::path out = TempDir("render");
  const RunResult r = Sumodrive("render-bev --config " + kSource +
                                "/experiments/configs/smoke.yaml --max-frames 30 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "frame_00000.png"));
  EXPECT_TRUE(fs::exists(out / "frame_00029.png"));
  EXPECT_FALSE(fs::exists(out / "frame_00030.png"));
  bool video = false;
  for (const auto& f : fs::directory_iterator(out))
    video = video || ((f.path().extension() == ".mp4" || f.path().extension() == ".avi") && fs::file_size(f) > 0);
  EXPECT_TRUE(video);
}

// Any SUMO network works: a real city (Bologna) with random routes planned by SUMO's router.
TEST(Cli, RealNetworkWithRandomRoutes) {
  const std::string net = SharedFile("real-networks/bologna_acosta_peds/bologna_acosta_peds.net.xml");
  if (net.empty())
    GTEST_SKIP() << "shared/real-networks/bologna_acosta_peds is absent (../shared or SUMODRIVE_SHARED_DIR); "
                    "skipping the real-network test";
  const fs::path d = TempDir("bologna");
  const fs::path cfg =
      Write(d / "c.yaml", "network: " + fs::weakly_canonical(net).string() +
                              "\nrandom_routes: {count: 2, min_length: 300, max_length: 700, seed: 3}\n"
                              "traffic: {vehicles: 30, pedestrians: 30}\n");
  const RunResult r = Sumodrive("batch --config " + cfg.string() + " --out " + (d / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(d / "out" / "summary.json");
  const auto s = nlohmann::json::parse(in);
  ASSERT_EQ(s["episodes"].size(), 2u);
  for (const auto& e : s["episodes"]) EXPECT_GE(e["route_completion"].get<double>(), 0.9) << e.dump();
}

}  // namespace

namespace {

// A fresh folder unique to this test run (two runs of the suite never share one).
fs::path UniqueTempDir(const std::string& name) {
  std::string tmpl = (fs::temp_directory_path() / ("sumodrive_cli_" + name + "_XXXXXX")).string();
  if (!mkdtemp(tmpl.data())) ADD_FAILURE() << "mkdtemp " << tmpl;
  return tmpl;
}

nlohmann::json ReadJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// summary.json without what differs between two runs of the same episodes: start time, wall time.
nlohmann::json Comparable(nlohmann::json s) {
  s.erase("run");
  for (auto& e : s["episodes"]) e.erase("wall_seconds");
  return s;
}

const std::string kSmoke = kSource + "/experiments/configs/smoke.yaml";

// The smoke scenario (its traffic and expect: bound) on two town01 routes of 150-300 m (random,
// fixed seed; ~45 s of driving each, against 135 and 184 s on smoke.yaml's routes), written
// into `dir`: for the tests of stopping and resuming a batch, which need two episodes, not
// their driving.
std::string ShortBatch(const fs::path& dir) {
  return Write(dir / "short.yaml",
               "scenario:\n  network: town01\n  random_routes: {count: 2, min_length: 150, max_length: 300, seed: 3}\n"
               "traffic: {vehicles: 30, pedestrians: 30}\nseeds: [0]\nexpect:\n  driving_score: {min: 0.9}\n")
      .string();
}

// A segfault in the process running an episode (as when SUMO crashes inside libsumo) costs
// that episode only: recorded crashed with the signal and the process's last stderr lines,
// scored DS 0 and IS 0, listed apart in summary.md; the batch runs the rest by itself, and
// --resume has nothing left to run.
TEST(Cli, CrashedEpisodeIsRecordedAndTheBatchGoesOn) {
  const fs::path out = UniqueTempDir("crash");
  const RunResult r =
      sd_test::Shell("SUMODRIVE_TEST_CRASH_EPISODE=town01_test_00:0:SEGV " + std::string(SD_BINARY_DIR) +
                     "/sumodrive batch --config " + kSmoke + " --out " + out.string());
  ASSERT_EQ(r.status, 1) << r.output;  // the crashed episode scores 0: smoke's DS >= 0.9 is missed
  EXPECT_NE(r.output.find("crashed (SIGSEGV)"), std::string::npos) << r.output;
  const nlohmann::json s = ReadJson(out / "summary.json");
  ASSERT_EQ(s["episodes"].size(), 2u);
  const auto& crashed = s["episodes"][0];
  EXPECT_EQ(crashed["route"], "town01_test_00");
  EXPECT_EQ(crashed["end"], "crashed");
  EXPECT_EQ(crashed["driving_score"].get<double>(), 0.0);
  EXPECT_EQ(crashed["infraction_score"].get<double>(), 0.0);
  EXPECT_EQ(crashed["crash"]["signal"], "SIGSEGV");
  ASSERT_FALSE(crashed["crash"]["last_stderr"].empty());
  EXPECT_NE(crashed["crash"]["last_stderr"].back().get<std::string>().find("test hook"), std::string::npos);
  EXPECT_EQ(s["episodes"][1]["end"], "completed");
  EXPECT_EQ(s["aggregate"]["crashed"].get<int>(), 1);
  EXPECT_NEAR(s["aggregate"]["infraction_score"]["mean"].get<double>(), 0.5, 1e-12);
  std::ifstream md(out / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text.find("## Crashed episodes"), std::string::npos) << text;
  EXPECT_NE(text.find("town01_test_00 seed 0: SIGSEGV"), std::string::npos) << text;

  const RunResult again = Sumodrive("batch --resume --config " + kSmoke + " --out " + out.string());
  EXPECT_EQ(again.status, 1) << again.output;
  EXPECT_EQ(again.output.find("[1/2]"), std::string::npos) << again.output;  // nothing reran
  EXPECT_EQ(again.output.find("[2/2]"), std::string::npos) << again.output;
  EXPECT_EQ(ReadJson(out / "summary.json")["episodes"], s["episodes"]);
}

// With libtraci, a SUMO server killed mid-episode costs that episode only: recorded crashed
// (DS, RC, IS 0) saying the server died, with its signal and the last lines; the next episode
// runs in a fresh worker with a fresh server and the batch exits by its bounds, not 3. The
// worker's stderr lines of the episode reach the JUnit report's <system-out>.
TEST(Cli, SumoServerKilledMidEpisodeIsRecordedCrashedAndTheBatchGoesOn) {
  const fs::path d = UniqueTempDir("server_killed");
  const fs::path cfg = Write(d / "c.yaml",
                             "network: town01\nroutes: [town01_test_00, town01_test_01]\nseeds: [0]\n"
                             "traffic: {vehicles: 5, pedestrians: 5, backend: libtraci}\n");
  const fs::path out = d / "out", xml = d / "report.xml";
  const RunResult r = sd_test::Shell("SUMODRIVE_TEST_KILL_SUMO_SERVER=town01_test_00:0:KILL " +
                                     std::string(SD_BINARY_DIR) + "/sumodrive batch --config " + cfg.string() +
                                     " --out " + out.string() + " --junit " + xml.string());
  ASSERT_EQ(r.status, 0) << r.output;  // no bounds: the crash is recorded, not a failure of the run
  EXPECT_NE(r.output.find("crashed (SIGKILL)"), std::string::npos) << r.output;
  const nlohmann::json s = ReadJson(out / "summary.json");
  ASSERT_EQ(s["episodes"].size(), 2u);
  const auto& crashed = s["episodes"][0];
  EXPECT_EQ(crashed["end"], "crashed");
  for (const char* k : {"driving_score", "route_completion", "infraction_score"})
    EXPECT_EQ(crashed[k].get<double>(), 0.0) << k;
  EXPECT_EQ(crashed["crash"]["signal"], "SIGKILL");
  EXPECT_NE(crashed["crash"]["reason"].get<std::string>().find("the SUMO server died (signal 9"), std::string::npos);
  std::string last;
  for (const auto& l : crashed["crash"]["last_stderr"]) last += l.get<std::string>() + "\n";
  EXPECT_NE(last.find("the SUMO server died (signal 9"), std::string::npos) << last;
  EXPECT_EQ(s["episodes"][1]["end"], "completed");
  EXPECT_GT(s["episodes"][1]["route_completion"].get<double>(), 0.9);
  EXPECT_EQ(s["aggregate"]["crashed"].get<int>(), 1);
  std::ifstream in(xml);
  const std::string junit((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(junit.find("message=\"the SUMO server died (signal 9"), std::string::npos) << junit;
  const std::size_t out_tag = junit.find("<system-out>");
  ASSERT_NE(out_tag, std::string::npos) << junit;
  EXPECT_NE(junit.find("test hook: sent signal 9 to 1 SUMO server(s)", out_tag), std::string::npos) << junit;
}

// The shell lines that start a batch into OUT in the background, wait until episodes.jsonl
// holds `lines` lines (header included) and send it `signal`; they print "status=N" (all
// output, the batch's stderr included, is captured).
std::string InterruptedBatch(const std::string& config, const fs::path& out, int lines, const std::string& signal) {
  const std::string log = (out / "episodes.jsonl").string();
  return "(" + std::string(SD_BINARY_DIR) + "/sumodrive batch --config " + config + " --out " + out.string() +
         " & p=$!; n=0; while [ \"$(cat " + log + " 2>/dev/null | wc -l)\" -lt " + std::to_string(lines) +
         " ] && [ $n -lt 600 ]; do sleep 0.05; n=$((n+1)); done; kill -" + signal + " $p; wait $p; echo status=$?)";
}

// SIGINT is not a crash: the batch abandons the running episode, keeps the finished one and
// exits 130; --resume runs the abandoned episode and ends with the summary of a run that was
// never interrupted. SIGTERM exits 143 the same way.
TEST(Cli, InterruptedBatchExits130AndResumesToTheUninterruptedSummary) {
  const fs::path d = UniqueTempDir("interrupt");
  const std::string config = ShortBatch(d);
  ASSERT_EQ(Sumodrive("batch --quiet --config " + config + " --out " + (d / "whole").string()).status, 0);
  const RunResult r = sd_test::Shell(InterruptedBatch(config, d / "cut", 2, "INT"));
  EXPECT_NE(r.output.find("status=130"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stopped by SIGINT"), std::string::npos) << r.output;
  const nlohmann::json cut = ReadJson(d / "cut" / "summary.json");
  ASSERT_EQ(cut["episodes"].size(), 1u) << cut.dump();
  EXPECT_EQ(cut["episodes"][0]["end"], "completed");
  const RunResult resumed = Sumodrive("batch --resume --config " + config + " --out " + (d / "cut").string());
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("[2/2]"), std::string::npos) << resumed.output;
  EXPECT_EQ(Comparable(ReadJson(d / "cut" / "summary.json")), Comparable(ReadJson(d / "whole" / "summary.json")));

  const RunResult term = sd_test::Shell(InterruptedBatch(config, d / "term", 1, "TERM"));
  EXPECT_NE(term.output.find("status=143"), std::string::npos) << term.output;
  EXPECT_EQ(ReadJson(d / "term" / "summary.json")["episodes"].size(), 0u);
}

// A batch that died while appending an episode leaves a torn last line in episodes.jsonl:
// --resume ignores it and runs that episode again.
TEST(Cli, ResumeIgnoresATornLastLine) {
  const fs::path d = UniqueTempDir("torn");
  const std::string config = ShortBatch(d);
  ASSERT_EQ(Sumodrive("batch --quiet --config " + config + " --out " + (d / "out").string()).status, 0);
  const nlohmann::json whole = ReadJson(d / "out" / "summary.json");
  const fs::path log = d / "out" / "episodes.jsonl";
  std::ifstream in(log);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  in.close();
  text.resize(text.rfind('\n', text.size() - 2) + 40);  // the last line cut after 39 characters
  sd_test::Write(log, text);
  const RunResult r = Sumodrive("batch --resume --config " + config + " --out " + (d / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("torn last line"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[2/2]"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("[1/2]"), std::string::npos) << r.output;
  EXPECT_EQ(Comparable(ReadJson(d / "out" / "summary.json")), Comparable(whole));
}

// While a batch runs, its --out folder is locked: a second batch into it exits 2 naming the
// first one's pid, and writes nothing there.
TEST(Cli, SecondBatchIntoARunningOnesFolderExitsTwoNamingItsPid) {
  const fs::path d = UniqueTempDir("lock");
  const std::string out = (d / "out").string();
  const RunResult r = sd_test::Shell("(" + std::string(SD_BINARY_DIR) + "/sumodrive batch --quiet --config " + kSmoke +
                                     " --out " + out + " & p=$!; echo first=$p; n=0; while [ ! -s " + out +
                                     "/episodes.jsonl ] && [ $n -lt 600 ]; do sleep 0.05; " + "n=$((n+1)); done; " +
                                     SD_BINARY_DIR + "/sumodrive batch --resume --config " + kSmoke + " --out " + out +
                                     "; echo second=$?; wait $p; echo first_status=$?)");
  EXPECT_NE(r.output.find("second=2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("first_status=0"), std::string::npos) << r.output;
  const std::size_t at = r.output.find("first=");
  ASSERT_NE(at, std::string::npos) << r.output;
  const std::string pid = r.output.substr(at + 6, r.output.find('\n', at) - at - 6);
  EXPECT_NE(r.output.find("in use by another sumodrive run (pid " + pid + ")"), std::string::npos) << r.output;
  EXPECT_EQ(ReadJson(d / "out" / "summary.json")["episodes"].size(), 2u);
}

// Bad input found while setting up (here an unknown observation source, raised building the
// env) exits 2 before anything is written: no --out folder is left behind.
TEST(Cli, SetupErrorLeavesNoOutFolder) {
  const fs::path d = UniqueTempDir("setup");
  const fs::path cfg = Write(d / "c.yaml", "network: town01\nobservation: {road: psychic}\n");
  const RunResult r = Sumodrive("batch --config " + cfg.string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("observation.road"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "out"));
}

// A network SUMO 1.15 refuses (a lane speed that is not a number; the classes it does not know
// are caught before SUMO sees the net, network_fixes_test) is bad input: exit 2 naming the
// file, before the --out folder exists.
TEST(Cli, NetworkSumoRefusesExitsTwoNamingIt) {
  const fs::path d = UniqueTempDir("sumo_refuses");
  std::ifstream in(kSource + "/networks/town01/town01.net.xml");
  std::string net((std::istreambuf_iterator<char>(in)), {});
  const std::size_t at = net.find(" speed=\"");
  ASSERT_NE(at, std::string::npos);
  net.replace(at, net.find('"', at + 8) + 1 - at, " speed=\"fast\"");
  Write(d / "bad_speed.net.xml", net);
  const fs::path cfg = Write(d / "c.yaml", "network: bad_speed.net.xml\nrandom_routes: {count: 1}\n");
  const RunResult r = Sumodrive("batch --config " + cfg.string() + " --out " + (d / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("bad_speed.net.xml: 'network': SUMO could not load it"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Invalid Number Format (double) fast"), std::string::npos) << r.output;  // SUMO's reason
  EXPECT_FALSE(fs::exists(d / "out"));
}

// --out that is a file or under /proc, and more episodes than --max-episodes, exit 2 naming
// the flag and the value.
TEST(Cli, BadOutFolderOrTooManyEpisodesExitsTwo) {
  const fs::path d = UniqueTempDir("badout");
  const fs::path file = Write(d / "a_file", "x");
  RunResult r = Sumodrive("batch --config " + kSmoke + " --out " + file.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'--out': '" + file.string() + "' is an existing file"), std::string::npos) << r.output;
  r = Sumodrive("batch --config " + kSmoke + " --out /proc/self/sumodrive_out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("/proc/self/sumodrive_out' is under /proc"), std::string::npos) << r.output;
  r = Sumodrive("batch --config " + kSmoke + " --max-episodes 1 --out " + (d / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("'--max-episodes': 2 routes x 1 seeds = 2 episodes, more than 1"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(d / "out"));
  r = Sumodrive("batch --config " + kSmoke + " --max-episodes 0");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--max-episodes"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// The same config and seed give the same episodes, bit for bit, on either backend.
TEST(Cli, BatchIsDeterministicAndBackendIndependent) {
  const fs::path d = TempDir("determinism");
  const std::string base =
      "network: " + kSource + "/networks/town01/town01.net.xml\n" + "routes: [town01_test_05]\nseeds: [4]\n";
  const fs::path a = Write(d / "a.yaml", base + "traffic: {vehicles: 40, pedestrians: 40}\n");
  const fs::path b = Write(d / "b.yaml", base + "traffic: {vehicles: 40, pedestrians: 40, backend: libtraci}\n");
  auto episodes = [&](const fs::path& cfg, const std::string& out) {
    const RunResult r = Sumodrive("batch --quiet --config " + cfg.string() + " --out " + (d / out).string());
    EXPECT_EQ(r.status, 0) << r.output;
    std::ifstream in(d / out / "summary.json");
    nlohmann::json e = nlohmann::json::parse(in)["episodes"];
    for (auto& x : e) x.erase("wall_seconds");
    return e;
  };
  const auto first = episodes(a, "a1"), again = episodes(a, "a2"), traci = episodes(b, "b");
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first, again);
  EXPECT_EQ(first, traci);
}

}  // namespace
