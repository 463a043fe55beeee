#include "perception/dataset/dataset_reconcile.hpp"

#include <cstdio>
#include <filesystem>

#include "perception/dataset/dataset_error.hpp"
#include "perception/dataset/episode_reader.hpp"

namespace sd {
namespace fs = std::filesystem;

namespace {

// What is wrong with the `i`-th listed episode `listed`, whose file is `file`; "" when nothing.
std::string ListedEpisodeProblem(const std::string& file, const IndexEpisode& listed, std::size_t i) {
  std::string problem;
  try {
    EpisodeReader r(file);
    if (r.frames() != listed.frames || r.meta().episode != listed.episode) problem = "does not match index.json";
  } catch (const DatasetError& e) {
    problem = e.what();
  }
  if (static_cast<int>(i) != listed.episode) problem = "index.json lists episodes out of order";
  return problem;
}

// Drops the first listed episode with a problem and all after it.
void DropBadEpisodes(const std::string& dir, DatasetIndex& index, bool quiet) {
  for (std::size_t i = 0; i < index.episodes.size(); ++i) {
    const std::string file = (fs::path(dir) / index.episodes[i].file).string();
    const std::string problem = ListedEpisodeProblem(file, index.episodes[i], i);
    if (!problem.empty()) {
      if (!quiet)
        std::fprintf(stderr, "collect: resume: %s: %s; re-collecting from episode %zu\n", file.c_str(), problem.c_str(),
                     i);
      index.episodes.resize(i);
      break;
    }
  }
}

// Appends the finished files that follow the index's last episode, as long as they are of
// this collection (episode number, seed and config hash).
void AdoptFinishedEpisodes(const std::string& dir, DatasetIndex& index, bool quiet) {
  while (true) {
    const int e = static_cast<int>(index.episodes.size());
    const fs::path file = fs::path(dir) / EpisodeFileName(e);
    if (!fs::exists(file)) break;
    try {
      EpisodeReader r(file.string());
      if (r.meta().episode != e || r.meta().collection_seed != index.seed ||
          TextHash(r.meta().config) != index.config_hash)
        break;
      index.episodes.push_back(ToIndexEntry(r.meta()));
      if (!quiet) std::fprintf(stderr, "collect: resume: adopted finished %s\n", file.c_str());
    } catch (const DatasetError&) {
      break;
    }
  }
}

void RemoveUnfinishedFiles(const std::string& dir, bool quiet) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.ends_with(".h5.tmp")) {
      if (!quiet) std::fprintf(stderr, "collect: resume: removing unfinished %s\n", entry.path().c_str());
      fs::remove(entry.path());
    }
  }
}

}  // namespace

void ReconcileDatasetIndex(const std::string& dir, DatasetIndex& index, bool quiet) {
  DropBadEpisodes(dir, index, quiet);
  AdoptFinishedEpisodes(dir, index, quiet);
  RemoveUnfinishedFiles(dir, quiet);
}

}  // namespace sd
