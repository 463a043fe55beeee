#include "perception/dataset/dataset_reader.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "perception/dataset/dataset_error.hpp"

namespace sd {
namespace fs = std::filesystem;

DatasetReader::DatasetReader(const std::string& dir, const std::string& split, bool quiet) : dir_(dir), quiet_(quiet) {
  if (split != "all" && split != "train" && split != "validation")
    throw DatasetError(dir, "unknown split '" + split + "' (use all, train or validation)");
  if (!fs::is_directory(dir)) throw DatasetError(dir, "no such dataset folder");
  const fs::path index_path = fs::path(dir) / "index.json";
  struct Candidate {
    std::string file;
    const IndexEpisode* entry = nullptr;
  };
  std::vector<Candidate> files;
  if (fs::exists(index_path)) {
    index_ = DatasetIndex::Load(index_path.string());
    for (const IndexEpisode& e : index_->episodes)
      if (split == "all" || e.split == split) files.push_back({(fs::path(dir) / e.file).string(), &e});
  } else {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name.starts_with("episode_") && name.ends_with(".h5")) names.push_back(entry.path().string());
    }
    std::sort(names.begin(), names.end());
    for (const auto& n : names) files.push_back({n, nullptr});
  }
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.ends_with(".h5.tmp"))
      Report(entry.path().string() +
             ": unfinished episode file (the collection was interrupted; `collect --resume` "
             "rewrites it)");
  }
  for (const Candidate& c : files) {
    try {
      auto ep = std::make_unique<EpisodeReader>(c.file);
      if (!index_ && split != "all" && ep->meta().split != split) continue;
      if (c.entry && ep->frames() != c.entry->frames)
        throw DatasetError(c.file, "has " + std::to_string(ep->frames()) + " frames, index.json says " +
                                       std::to_string(c.entry->frames));
      first_.push_back(total_);
      total_ += ep->frames();
      episodes_.push_back(std::move(ep));
    } catch (const DatasetError& e) {
      Report(std::string(e.what()) + " (skipped)");
    }
  }
}

std::pair<int, std::int64_t> DatasetReader::Locate(std::int64_t global) const {
  if (global < 0 || global >= total_)
    throw DatasetError(dir_,
                       "frame " + std::to_string(global) + " out of range (" + std::to_string(total_) + " frames)");
  const auto it = std::upper_bound(first_.begin(), first_.end(), global);
  const int slot = static_cast<int>(it - first_.begin()) - 1;
  return {slot, global - first_[slot]};
}

void DatasetReader::Read(std::int64_t global, DatasetFrame& frame, bool with_bev, bool with_cameras) const {
  const auto [slot, i] = Locate(global);
  episodes_[slot]->Read(i, frame, with_bev, with_cameras);
}

std::vector<std::string> DatasetReader::skipped() const {
  std::lock_guard<std::mutex> lock(skipped_mutex_);
  return skipped_;
}

void DatasetReader::Report(const std::string& problem) const {
  {
    std::lock_guard<std::mutex> lock(skipped_mutex_);
    skipped_.push_back(problem);
  }
  if (!quiet_) std::fprintf(stderr, "dataset: warning: %s\n", problem.c_str());
}

}  // namespace sd
