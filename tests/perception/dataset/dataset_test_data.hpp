// Helpers of the dataset tests: small synthetic episodes (seeded random fields, a 15-plane
// 16x16 BEV, two cameras) written with EpisodeWriter into fresh temp folders, plus an index.
#pragma once

#include <cstring>
#include <filesystem>
#include <random>
#include <string>

#include "perception/dataset/dataset_index.hpp"
#include "perception/dataset/episode_writer.hpp"
#include "tests/temp_dir.hpp"

namespace sd_test {
namespace fs = std::filesystem;

// A fresh, empty folder unique to this test run (tests/temp_dir.hpp).
inline fs::path FreshDir(const std::string& name) { return TestTempDir("dataset_" + name); }

inline sd::EpisodeMeta SmallMeta(int episode, const std::string& split = "train") {
  sd::EpisodeMeta m;
  m.episode = episode;
  m.town = "town01";
  m.network = "town01.net.xml";
  m.collection_seed = 5;
  m.episode_seed = 1234567ULL + episode;
  m.split = split;
  m.route = "town01_train_0" + std::to_string(episode);
  m.route_edges = "A0B0 B0B1";
  m.vehicles = 10;
  m.pedestrians = 20;
  m.weather_preset = "WetNoon";
  m.config = "collect:\n  towns: [town01]\n";
  m.config_name = "test";
  m.camera_names = {"front", "left"};
  m.camera_width = 8;
  m.camera_height = 4;
  m.bev_planes = 15;
  m.bev_height = 16;
  m.bev_width = 16;
  m.target_xy = {{1.5, 2.5}, {50.25, -3.0}};
  m.target_latlon = {{44.1, 11.2}, {44.2, 11.3}};
  m.target_s = {0.0, 49.0};
  m.target_command = {0, 1};
  m.waypoints = {{0, 0, 0.1}, {1, 0, 0.2}, {2, 0.1, 0.3}};
  return m;
}

// A frame whose every field is drawn from `rng` (BEV bytes random: incompressible).
inline sd::DatasetFrame RandomFrame(std::mt19937_64& rng, std::int64_t tick) {
  sd::DatasetFrame f;
  std::uniform_real_distribution<double> u(-100, 100);
  f.tick = tick;
  f.jpeg.resize(2);
  for (auto& j : f.jpeg) {
    j.resize(10 + rng() % 50);
    for (auto& b : j) b = static_cast<std::uint8_t>(rng());
  }
  f.bev.resize(15 * 16 * 16);
  for (auto& b : f.bev) b = static_cast<std::uint8_t>(rng());
  for (auto& v : f.measurements) v = static_cast<float>(u(rng));
  for (auto& v : f.gnss) v = u(rng);
  for (auto& v : f.imu) v = u(rng);
  f.speed = u(rng);
  for (auto& v : f.pose) v = u(rng);
  for (auto& v : f.velocity) v = u(rng);
  f.target_index = static_cast<std::int32_t>(rng() % 7);
  for (auto& v : f.target_gnss) v = u(rng);
  for (auto& v : f.target_ego) v = static_cast<float>(u(rng));
  for (auto& v : f.target_command) v = static_cast<std::uint8_t>(rng() % 4);
  f.red_light = static_cast<std::uint8_t>(rng() % 2);
  f.light_state = static_cast<std::uint8_t>(rng() % 4);
  f.light_distance = static_cast<float>(u(rng));
  for (auto& v : f.weather) v = static_cast<float>(u(rng));
  for (auto& v : f.action) v = static_cast<float>(u(rng));
  for (auto& v : f.expert_action) v = static_cast<float>(u(rng));
  f.perturbation = static_cast<std::uint8_t>(rng() % 3);
  return f;
}

// Lists finished episode `e` (meta `m`, `frames` frames) in `index`.
inline void AddToIndex(sd::DatasetIndex& index, int e, const sd::EpisodeMeta& m, std::int64_t frames) {
  sd::IndexEpisode ie;
  ie.episode = e;
  ie.file = sd::EpisodeFileName(e);
  ie.town = m.town;
  ie.route = m.route;
  ie.split = m.split;
  ie.frames = frames;
  ie.end = "completed";
  index.episodes.push_back(ie);
}

// Writes episodes 0..n-1 of `frames` frames each into `dir`, with index.json.
inline void WriteSmallDataset(const fs::path& dir, int n, int frames, std::uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  sd::DatasetIndex index;
  index.config_name = "test";
  index.config_hash = sd::TextHash("x");
  index.seed = 5;
  index.target_frames = static_cast<std::int64_t>(n) * frames;
  index.towns = {"town01"};
  index.complete = true;
  for (int e = 0; e < n; ++e) {
    sd::EpisodeMeta m = SmallMeta(e, e == n - 1 ? "validation" : "train");
    sd::EpisodeWriterOptions opt;
    opt.small_chunk = 3;
    sd::EpisodeWriter w((dir / sd::EpisodeFileName(e)).string(), m, opt);
    for (int i = 0; i < frames; ++i) w.Append(RandomFrame(rng, i));
    m.end = "completed";
    w.Finish(m);
    AddToIndex(index, e, m, frames);
  }
  index.Save((dir / "index.json").string());
}

}  // namespace sd_test
