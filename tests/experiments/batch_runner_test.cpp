// The batch runs its episodes in worker processes; that must not change them. RunEpisode is a
// pure function of (config, route, seed): the same routes and seeds driven here, in this
// process, in the batch's order, give the episodes of the batch's summary.json bit for bit.
#include "experiments/batch_runner.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.hpp"
#include "experiments/batch_scene.hpp"
#include "experiments/episode_runner.hpp"
#include "temp_folder.hpp"

namespace sd {
namespace {

TEST(BatchRunner, EpisodesRunInTheWorkerEqualTheSameEpisodesRunInProcess) {
  sd_test::TempFolder d("batch_in_process");
  const std::string config = std::string(SD_SOURCE_DIR) + "/experiments/configs/smoke.yaml";
  const sd_test::RunResult r =
      sd_test::Sumodrive("batch --quiet --seeds 1 --config " + config + " --out " + (d.path() / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(d.path() / "out" / "summary.json");
  nlohmann::json batch = nlohmann::json::parse(in)["episodes"];

  nlohmann::json here = nlohmann::json::array();
  {
    std::unique_ptr<BatchScene> scene = MakeBatchScene(config, "autopilot");
    // Seed 1, not smoke.yaml's 0: a worker that dropped --seeds would drive other episodes.
    for (const Route& route : scene->routes)
      here.push_back(EpisodeToJson(RunEpisode(*scene->env, *scene->agent, route, 1)));
  }
  for (auto* list : {&batch, &here})
    for (auto& e : *list) e.erase("wall_seconds");
  ASSERT_EQ(batch.size(), 2u);
  EXPECT_EQ(batch, here);
}

}  // namespace
}  // namespace sd
