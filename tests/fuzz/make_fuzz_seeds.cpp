// make_fuzz_seeds OUT_DIR MODEL.pt...: writes the seeds of the fuzz targets that cannot take
// shipped files as they are: the "meta" JSON text of each checkpoint (PPO ones into
// OUT_DIR/policy_checkpoint_meta, perception ones into OUT_DIR/perception_checkpoint_meta)
// and a small dataset index made by DatasetIndex::ToJson (OUT_DIR/dataset_index).
#include <torch/torch.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "perception/dataset/dataset_index.hpp"

namespace {

void WriteText(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

void WriteCheckpointSeed(const std::filesystem::path& out, const std::string& model) {
  torch::serialize::InputArchive archive;
  archive.load_from(model);
  c10::IValue meta;
  if (!archive.try_read("meta", meta) || !meta.isString()) throw std::runtime_error(model + ": no meta string");
  const std::string text = meta.toStringRef();
  const bool ppo = text.find("\"sumodrive-ppo\"") != std::string::npos;
  const auto stem = std::filesystem::path(model).stem().string();
  WriteText(out / (ppo ? "policy_checkpoint_meta" : "perception_checkpoint_meta") / (stem + ".json"), text);
}

void WriteDatasetIndexSeed(const std::filesystem::path& out) {
  sd::DatasetIndex index;
  index.config_name = "collect";
  index.config_hash = sd::TextHash("collect: {}\n");
  index.target_frames = 200;
  index.towns = {"town01", "town02"};
  for (int i = 0; i < 2; ++i) {
    sd::IndexEpisode e;
    e.episode = i;
    e.file = sd::EpisodeFileName(i);
    e.town = index.towns[i];
    e.route = "r" + std::to_string(i);
    e.split = i == 0 ? "train" : "validation";
    e.end = "completed";
    e.weather = "ClearNoon";
    e.frames = 100;
    e.red_light_frames = 7;
    e.vehicles = 10;
    e.pedestrians = 5;
    index.episodes.push_back(e);
  }
  index.complete = true;
  WriteText(out / "dataset_index" / "index.json", index.ToJson().dump(1) + "\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: make_fuzz_seeds OUT_DIR MODEL.pt...\n";
    return 2;
  }
  try {
    const std::filesystem::path out(argv[1]);
    for (int i = 2; i < argc; ++i) WriteCheckpointSeed(out, argv[i]);
    WriteDatasetIndexSeed(out);
  } catch (const std::exception& e) {
    std::cerr << "make_fuzz_seeds: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
