#include "experiments/mpi_train.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/runtime_failure.hpp"

namespace sd {
namespace fs = std::filesystem;

namespace {

// The bytes of DIR/last.pt when resuming from it, else "".
std::string CheckpointBytes(const std::string& dir, bool resume) {
  const fs::path last = fs::path(dir) / "last.pt";
  if (!resume || !fs::exists(last)) return "";
  std::ifstream in(last, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in && !in.eof()) throw RuntimeFailure("cannot read " + last.string() + " to send it to the other ranks");
  return bytes.str();
}

std::string MakePrivateDir(int rank) {
  std::string pattern =
      (fs::temp_directory_path() / ("sumodrive-train-rank" + std::to_string(rank) + "-XXXXXX")).string();
  if (!mkdtemp(pattern.data())) throw RuntimeFailure("cannot make a temp folder " + pattern + " for this rank");
  return pattern;
}

}  // namespace

DdppoRank::DdppoRank(MpiWorld& world, TrainerSetup* setup) : world_(world), sync_(world) {
  setup->sync = &sync_;
  nlohmann::json seeds = nlohmann::json::array();
  for (int r = 0; r < world.size(); ++r) seeds.push_back(RankSeed(setup->ppo.seed, r));
  setup->meta["ddppo"] = {{"ranks", world.size()}, {"rank_seeds", seeds}};
  const std::string ckpt = world.Broadcast(world.root() ? CheckpointBytes(setup->out_dir, setup->resume) : "");
  if (world.root()) {
    if (!setup->quiet)
      std::fprintf(stderr, "sumodrive train: DD-PPO over %d ranks x %d env workers, rank seeds %s\n", world.size(),
                   setup->ppo.n_envs, seeds.dump().c_str());
    return;
  }
  private_dir_ = MakePrivateDir(world.rank());
  if (!ckpt.empty()) std::ofstream(fs::path(private_dir_) / "last.pt", std::ios::binary) << ckpt;
  setup->out_dir = private_dir_;
  setup->quiet = true;
  setup->evaluate = nullptr;
  setup->after_update = nullptr;
}

DdppoRank::~DdppoRank() {
  if (private_dir_.empty()) return;
  std::error_code ec;
  fs::remove_all(private_dir_, ec);
}

void DdppoRank::Report() const {
  if (!world_.root() || sync_.reductions() == 0) return;
  std::fprintf(stderr, "sumodrive train: DD-PPO: %ld gradient all-reduces of %zu floats over %d ranks, %.2f ms each\n",
               sync_.reductions(), sync_.floats(), world_.size(), 1e3 * sync_.reduce_seconds() / sync_.reductions());
}

}  // namespace sd
