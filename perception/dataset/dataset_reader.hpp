// DatasetReader: random access to the frames of a driving-dataset folder (the episodes of
// its index.json, or every episode_*.h5 when there is no index), optionally one split only.
// Episode files that are unfinished (*.h5.tmp), truncated, corrupt or disagree with the
// index are reported (stderr and skipped()) and left out; frames are numbered 0..size()-1
// over the usable episodes in episode order. Thread-safe (reads hold the HDF5 mutex).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "perception/dataset/dataset_frame.hpp"
#include "perception/dataset/dataset_index.hpp"
#include "perception/dataset/episode_reader.hpp"

namespace sd {

class DatasetReader {
 public:
  // split: all | train | validation. Throws DatasetError when `dir` is not a dataset folder
  // or its index is unreadable; `quiet` keeps the skip reports off stderr.
  explicit DatasetReader(const std::string& dir, const std::string& split = "all", bool quiet = false);

  std::int64_t size() const { return total_; }
  int episodes() const { return static_cast<int>(episodes_.size()); }
  const EpisodeMeta& episode_meta(int slot) const { return episodes_[slot]->meta(); }
  const EpisodeReader& episode(int slot) const { return *episodes_[slot]; }
  // (episode slot, frame within it) of frame `global`.
  std::pair<int, std::int64_t> Locate(std::int64_t global) const;
  // Frame `global`; throws DatasetError (naming the file) on unreadable data.
  void Read(std::int64_t global, DatasetFrame& frame, bool with_bev = true, bool with_cameras = true) const;
  // "file: reason" of each file left out (also those found unreadable later by Report).
  std::vector<std::string> skipped() const;
  // Records a problem found while reading (e.g. by the batch loader) and prints it.
  void Report(const std::string& problem) const;
  const std::optional<DatasetIndex>& index() const { return index_; }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  bool quiet_ = false;
  std::optional<DatasetIndex> index_;
  std::vector<std::unique_ptr<EpisodeReader>> episodes_;
  std::vector<std::int64_t> first_;  // global index of each episode's frame 0
  std::int64_t total_ = 0;
  mutable std::mutex skipped_mutex_;
  mutable std::vector<std::string> skipped_;
};

}  // namespace sd
