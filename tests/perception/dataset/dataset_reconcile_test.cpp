// ReconcileDatasetIndex on small synthetic folders: a listed episode that is missing or
// disagrees with the index is dropped with all after it, finished files the index missed are
// adopted only when they are of the same collection, and unfinished *.h5.tmp files go.
#include "perception/dataset/dataset_reconcile.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "dataset_test_data.hpp"
#include "perception/dataset/episode_writer.hpp"

namespace sd {
namespace {

using sd_test::FreshDir;
using sd_test::SmallMeta;
using sd_test::WriteSmallDataset;
namespace fs = std::filesystem;

// Four finished episodes of 5 frames, listed in index.json.
DatasetIndex FourEpisodes(const fs::path& dir) {
  WriteSmallDataset(dir, 4, 5);
  return DatasetIndex::Load((dir / "index.json").string());
}

TEST(DatasetReconcile, KeepsAConsistentFolderAsItIs) {
  const fs::path dir = FreshDir("reconcile_same");
  DatasetIndex index = FourEpisodes(dir);
  ReconcileDatasetIndex(dir.string(), index, true);
  ASSERT_EQ(index.episodes.size(), 4u);
  EXPECT_EQ(index.frames(), 20);
}

TEST(DatasetReconcile, DropsAMissingEpisodeAndAllAfterIt) {
  const fs::path dir = FreshDir("reconcile_missing");
  DatasetIndex index = FourEpisodes(dir);
  fs::remove(dir / EpisodeFileName(1));
  ReconcileDatasetIndex(dir.string(), index, true);
  ASSERT_EQ(index.episodes.size(), 1u);
  EXPECT_EQ(index.episodes[0].file, EpisodeFileName(0));
}

TEST(DatasetReconcile, DropsAnEpisodeThatDisagreesWithTheIndex) {
  const fs::path dir = FreshDir("reconcile_mismatch");
  DatasetIndex index = FourEpisodes(dir);
  index.episodes[2].frames = 6;
  ReconcileDatasetIndex(dir.string(), index, true);
  EXPECT_EQ(index.episodes.size(), 2u);
}

TEST(DatasetReconcile, AdoptsFinishedFilesOfTheSameCollectionOnly) {
  const fs::path dir = FreshDir("reconcile_adopt");
  DatasetIndex index = FourEpisodes(dir);
  index.episodes.resize(2);  // a crash after episode 3's rename, before its index write
  DatasetIndex other = index;
  ReconcileDatasetIndex(dir.string(), other, true);  // index.json's hash is not the files' config
  EXPECT_EQ(other.episodes.size(), 2u);

  index.config_hash = TextHash(SmallMeta(0).config);
  ReconcileDatasetIndex(dir.string(), index, true);
  ASSERT_EQ(index.episodes.size(), 4u);
  const IndexEpisode& e = index.episodes[3];
  EXPECT_EQ(e.episode, 3);
  EXPECT_EQ(e.file, EpisodeFileName(3));
  EXPECT_EQ(e.split, "validation");
  EXPECT_EQ(e.frames, 5);
  EXPECT_EQ(e.end, "completed");
  EXPECT_EQ(e.weather, "WetNoon");
}

TEST(DatasetReconcile, RemovesUnfinishedFiles) {
  const fs::path dir = FreshDir("reconcile_tmp");
  DatasetIndex index = FourEpisodes(dir);
  std::ofstream(dir / (EpisodeFileName(4) + ".tmp")) << "partial";
  ReconcileDatasetIndex(dir.string(), index, true);
  EXPECT_FALSE(fs::exists(dir / (EpisodeFileName(4) + ".tmp")));
  EXPECT_EQ(index.episodes.size(), 4u);
}

}  // namespace
}  // namespace sd
