// Soak (opt-in: -DSUMODRIVE_SOAK=ON, `ctest -L soak`): about SUMODRIVE_SOAK_STEPS env steps
// (default 1,000,000) through `sumodrive batch` on town01's test routes at the demo traffic,
// sampling the resident memory of the batch and its episode worker once a second. The peak
// in the last tenth of the episodes must be within 5 % of the peak in the first tenth (from
// the first finished episode on, so the worker's start-up is not counted): memory does not
// grow with the run. Prints the samples' summary for the README.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/temp_dir.hpp"

extern char** environ;

namespace {
namespace fs = std::filesystem;

long RssKb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  return 0;
}

// The resident memory of `pid` and its children (the episode worker), kB.
long TreeRssKb(pid_t pid) {
  long kb = RssKb(pid);
  std::ifstream children("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  pid_t c = 0;
  while (children >> c) kb += RssKb(c);
  return kb;
}

long Lines(const fs::path& file) {
  std::ifstream in(file);
  return std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n');
}

struct Sample {
  long episodes = 0, rss_kb = 0;
};

TEST(Soak, BatchMemoryDoesNotGrowWithTheRun) {
  const char* steps_env = std::getenv("SUMODRIVE_SOAK_STEPS");
  const long steps = steps_env ? std::atol(steps_env) : 1000000;
  const int seeds = static_cast<int>(std::max(2L, steps / (6 * 1300)));  // ~1300 steps per test-route episode
  const fs::path dir = sd_test::TestTempRootPath() / "soak";
  fs::create_directories(dir);
  std::ostringstream cfg;
  cfg << "network: town01\nroutes: test\ntraffic: {vehicles: 60, pedestrians: 60}\nseeds: [";
  for (int s = 0; s < seeds; ++s) cfg << (s ? ", " : "") << s;
  cfg << "]\n";
  std::ofstream(dir / "soak.yaml") << cfg.str();
  const std::string exe = std::string(SD_BINARY_DIR) + "/sumodrive", config = (dir / "soak.yaml").string(),
                    out = (dir / "out").string();
  std::vector<std::string> args = {exe, "batch", "--config", config, "--out", out, "--quiet"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  std::vector<Sample> samples;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    samples.push_back({Lines(fs::path(out) / "episodes.jsonl"), TreeRssKb(pid)});
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "batch status " << status;
  std::ifstream in(fs::path(out) / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  long total_steps = 0;
  for (const auto& e : summary["episodes"]) total_steps += e["steps"].get<long>();
  const long episodes = static_cast<long>(summary["episodes"].size());
  long first = 0, last = 0;
  for (const Sample& s : samples) {
    if (s.episodes >= 1 && s.episodes <= std::max(1L, episodes / 10))
      first = std::max(first, s.rss_kb);  // after warm-up
    if (s.episodes >= episodes - episodes / 10) last = std::max(last, s.rss_kb);
  }
  const double growth = first > 0 ? static_cast<double>(last - first) / first : 1.0;
  std::printf(
      "soak: %ld episodes, %ld env steps, %zu samples; peak RSS (batch + worker) first tenth %ld kB, last "
      "tenth %ld kB: growth %+.2f %%\n",
      episodes, total_steps, samples.size(), first, last, 100 * growth);
  EXPECT_GT(first, 0);
  EXPECT_GT(last, 0);
  EXPECT_LT(growth, 0.05);
}

}  // namespace
