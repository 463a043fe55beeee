#include "perception/dataset/dataset_index.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "perception/dataset/dataset_error.hpp"
#include "perception/dataset/dataset_frame.hpp"
#include "perception/dataset/episode_writer.hpp"

namespace sd {
namespace fs = std::filesystem;
using nlohmann::json;

std::int64_t DatasetIndex::frames() const {
  std::int64_t n = 0;
  for (const auto& e : episodes) n += e.frames;
  return n;
}

std::int64_t DatasetIndex::frames_of(const std::string& split) const {
  std::int64_t n = 0;
  for (const auto& e : episodes)
    if (e.split == split) n += e.frames;
  return n;
}

json DatasetIndex::ToJson() const {
  json eps = json::array();
  std::map<std::string, std::pair<int, std::int64_t>> per_town;
  std::int64_t red = 0;
  int truncated = 0, train_eps = 0, val_eps = 0;
  for (const auto& e : episodes) {
    eps.push_back({{"episode", e.episode},
                   {"file", e.file},
                   {"town", e.town},
                   {"route", e.route},
                   {"split", e.split},
                   {"frames", e.frames},
                   {"red_light_frames", e.red_light_frames},
                   {"truncated", e.truncated},
                   {"end", e.end},
                   {"vehicles", e.vehicles},
                   {"pedestrians", e.pedestrians},
                   {"weather", e.weather}});
    per_town[e.town].first += 1;
    per_town[e.town].second += e.frames;
    red += e.red_light_frames;
    truncated += e.truncated ? 1 : 0;
    (e.split == "validation" ? val_eps : train_eps) += 1;
  }
  json towns_json = json::object();
  for (const auto& [town, c] : per_town) towns_json[town] = {{"episodes", c.first}, {"frames", c.second}};
  return {{"format", kDatasetFormatName},
          {"format_version", kDatasetFormatVersion},
          {"config_name", config_name},
          {"config_hash", config_hash},
          {"seed", seed},
          {"target_frames", target_frames},
          {"dt", dt},
          {"validation_every", validation_every},
          {"towns", towns},
          {"complete", complete},
          {"totals",
           {{"episodes", episodes.size()},
            {"frames", frames()},
            {"train_episodes", train_eps},
            {"validation_episodes", val_eps},
            {"train_frames", frames_of("train")},
            {"validation_frames", frames_of("validation")},
            {"red_light_frames", red},
            {"truncated_episodes", truncated},
            {"per_town", towns_json}}},
          {"episodes", eps}};
}

DatasetIndex DatasetIndex::FromJson(const json& j, const std::string& file) {
  DatasetIndex x;
  try {
    if (j.at("format").get<std::string>() != kDatasetFormatName)
      throw DatasetError(file, std::string("'format' is not ") + kDatasetFormatName);
    if (j.at("format_version").get<int>() != kDatasetFormatVersion)
      throw DatasetError(file, "format_version " + std::to_string(j.at("format_version").get<int>()) +
                                   ", this program reads " + std::to_string(kDatasetFormatVersion));
    x.config_name = j.at("config_name").get<std::string>();
    x.config_hash = j.at("config_hash").get<std::string>();
    x.seed = j.at("seed").get<std::uint64_t>();
    x.target_frames = j.at("target_frames").get<std::int64_t>();
    x.dt = j.at("dt").get<double>();
    x.validation_every = j.at("validation_every").get<int>();
    x.towns = j.at("towns").get<std::vector<std::string>>();
    x.complete = j.at("complete").get<bool>();
    for (const json& e : j.at("episodes")) {
      IndexEpisode ep;
      ep.episode = e.at("episode").get<int>();
      ep.file = e.at("file").get<std::string>();
      ep.town = e.at("town").get<std::string>();
      ep.route = e.at("route").get<std::string>();
      ep.split = e.at("split").get<std::string>();
      ep.frames = e.at("frames").get<std::int64_t>();
      ep.red_light_frames = e.at("red_light_frames").get<std::int64_t>();
      ep.truncated = e.at("truncated").get<bool>();
      ep.end = e.at("end").get<std::string>();
      ep.vehicles = e.at("vehicles").get<int>();
      ep.pedestrians = e.at("pedestrians").get<int>();
      ep.weather = e.at("weather").get<std::string>();
      x.episodes.push_back(ep);
    }
  } catch (const json::exception& e) {
    throw DatasetError(file, std::string("malformed index: ") + e.what());
  }
  return x;
}

DatasetIndex DatasetIndex::Load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DatasetError(path, "cannot read the index");
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {
    throw DatasetError(path, std::string("the index is not JSON (") + e.what() + ")");
  }
  return FromJson(j, path);
}

void DatasetIndex::Save(const std::string& path) const {
  const std::string text = ToJson().dump(1) + "\n";
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw DatasetError(path, "cannot write the index (is the folder writable?)");
  const bool ok =
      std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0 && fsync(fileno(f)) == 0;
  std::fclose(f);
  if (!ok) {
    std::remove(tmp.c_str());
    throw DatasetError(path, "writing the index failed (disk full?)");
  }
  fs::rename(tmp, path);
}

std::string TextHash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string EpisodeFileName(int episode) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "episode_%06d.h5", episode);
  return buf;
}

IndexEpisode ToIndexEntry(const EpisodeMeta& m) {
  IndexEpisode e;
  e.episode = m.episode;
  e.file = EpisodeFileName(m.episode);
  e.town = m.town;
  e.route = m.route;
  e.split = m.split;
  e.end = m.end;
  e.weather = m.weather_preset;
  e.frames = m.frames;
  e.red_light_frames = m.red_light_frames;
  e.vehicles = m.vehicles;
  e.pedestrians = m.pedestrians;
  e.truncated = m.truncated;
  return e;
}

}  // namespace sd
