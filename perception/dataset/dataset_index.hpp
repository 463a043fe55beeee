// DatasetIndex: `index.json` of a driving-dataset folder: how it was collected (config name
// and hash, seed, target size), one entry per finished episode file (town, route, split,
// frames, red-light frames, truncated) and the totals. Rewritten atomically after every
// episode; it is what `collect --resume` continues from (ReconcileDatasetIndex, in
// dataset_reconcile.hpp, first brings it to the files on disk) and what readers list.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sd {

struct EpisodeMeta;

struct IndexEpisode {
  int episode = 0;
  std::string file;  // relative to the folder
  std::string town, route, split, end, weather;
  std::int64_t frames = 0, red_light_frames = 0;
  int vehicles = 0, pedestrians = 0;
  bool truncated = false;
};

struct DatasetIndex {
  std::string config_name, config_hash;  // hash: FNV-1a of the config file's text, hex
  std::uint64_t seed = 0;
  std::int64_t target_frames = 0;  // the size asked for (frames)
  double dt = 0.1;                 // s per frame
  int validation_every = 10;
  std::vector<std::string> towns;
  std::vector<IndexEpisode> episodes;  // in episode order, 0, 1, 2, ...
  bool complete = false;               // target_frames reached

  std::int64_t frames() const;
  std::int64_t frames_of(const std::string& split) const;

  nlohmann::json ToJson() const;
  static DatasetIndex FromJson(const nlohmann::json& j, const std::string& file);  // throws DatasetError
  // Reads DIR/index.json; throws DatasetError naming the file when unreadable.
  static DatasetIndex Load(const std::string& path);
  // Writes to a temporary name in the same folder, fsyncs and renames.
  void Save(const std::string& path) const;
};

// FNV-1a 64-bit of a text, as 16 hex digits.
std::string TextHash(const std::string& text);
// File name of episode `i` inside the dataset folder: episode_000042.h5.
std::string EpisodeFileName(int episode);
// The index entry of a finished episode file, from its attributes.
IndexEpisode ToIndexEntry(const EpisodeMeta& meta);

}  // namespace sd
