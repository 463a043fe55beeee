// BatchLoader: every frame once per epoch, a shuffled order that depends only on (seed,
// epoch), contiguous batches, JPEG decoding; and the per-episode split is stable for a seed.
#include "perception/dataset/batch_loader.hpp"

#include <gtest/gtest.h>

#include <set>

#include "dataset_test_data.hpp"
#include "perception/dataset/camera_codec.hpp"
#include "perception/dataset/dataset_split.hpp"

namespace sd {
namespace {

TEST(BatchLoader, EachEpochVisitsEveryFrameOnceInASeededOrder) {
  const auto dir = sd_test::FreshDir("loader");
  sd_test::WriteSmallDataset(dir, 3, 10);
  DatasetReader reader(dir.string(), "all", true);
  ASSERT_EQ(reader.size(), 30);
  BatchLoaderOptions opt;
  opt.batch_size = 8;
  opt.seed = 3;
  opt.decode_cameras = false;  // the synthetic JPEGs are random bytes
  BatchLoader loader(reader, opt);
  EXPECT_EQ(loader.batches_per_epoch(), 4);
  std::vector<std::int64_t> epoch0;
  for (int epoch : {0, 1}) {
    loader.StartEpoch(epoch);
    std::vector<std::int64_t> seen;
    Batch b;
    std::vector<int> sizes;
    while (loader.Next(b)) {
      sizes.push_back(b.size);
      ASSERT_EQ(b.bev.size(), static_cast<std::size_t>(b.size) * 15 * 16 * 16);
      ASSERT_EQ(b.measurements.size(), static_cast<std::size_t>(b.size) * 6);
      ASSERT_EQ(b.target_ego.size(), static_cast<std::size_t>(b.size) * 10);
      for (int k = 0; k < b.size; ++k) {
        DatasetFrame f;
        reader.Read(b.index[k], f);
        ASSERT_EQ(0, std::memcmp(f.bev.data(), b.bev.data() + k * f.bev.size(), f.bev.size()));
        ASSERT_EQ(f.red_light, b.red_light[k]);
      }
      seen.insert(seen.end(), b.index.begin(), b.index.end());
    }
    EXPECT_EQ(sizes, (std::vector<int>{8, 8, 8, 6}));
    EXPECT_EQ(seen, loader.Order(epoch));
    EXPECT_EQ(std::set<std::int64_t>(seen.begin(), seen.end()).size(), 30u);
    if (epoch == 0)
      epoch0 = seen;
    else
      EXPECT_NE(seen, epoch0) << "each epoch is shuffled anew";
  }
  BatchLoader again(reader, opt);
  EXPECT_EQ(again.Order(0), epoch0) << "the order is a function of (seed, epoch)";
  // Restarting an epoch mid-way is clean.
  loader.StartEpoch(0);
  Batch b;
  ASSERT_TRUE(loader.Next(b));
  loader.StartEpoch(1);
  int n = 0;
  while (loader.Next(b)) n += b.size;
  EXPECT_EQ(n, 30);
}

TEST(BatchLoader, DecodesCameraImages) {
  const auto dir = sd_test::FreshDir("loader_jpeg");
  EpisodeMeta m = sd_test::SmallMeta(0);
  m.camera_width = 32;
  m.camera_height = 16;
  std::vector<std::uint8_t> rgb(32 * 16 * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>((i / 3) % 32 * 8);
  std::mt19937_64 rng(2);
  {
    EpisodeWriter w((dir / EpisodeFileName(0)).string(), m);
    for (int i = 0; i < 3; ++i) {
      DatasetFrame f = sd_test::RandomFrame(rng, i);
      f.jpeg = {EncodeJpeg(rgb.data(), 32, 16, 95), EncodeJpeg(rgb.data(), 32, 16, 95)};
      w.Append(f);
    }
    w.Finish(m);
  }
  DatasetReader reader(dir.string(), "all", true);
  BatchLoaderOptions opt;
  opt.batch_size = 2;
  BatchLoader loader(reader, opt);
  loader.StartEpoch(0);
  Batch b;
  ASSERT_TRUE(loader.Next(b));
  ASSERT_EQ(b.rgb.size(), 2u * 2 * rgb.size());
  double err = 0;
  for (std::size_t i = 0; i < rgb.size(); ++i) err += std::abs(b.rgb[i] - rgb[i]);
  EXPECT_LT(err / rgb.size(), 6.0) << "JPEG at quality 95 is close to the original";
}

TEST(DatasetSplit, StableForASeedAndOneInEachBlock) {
  for (std::uint64_t seed : {0ULL, 1ULL, 77ULL}) {
    for (int block = 0; block < 20; ++block) {
      int held = 0;
      for (int e = block * 10; e < block * 10 + 10; ++e) {
        const bool v = IsValidationEpisode(seed, e, 10);
        EXPECT_EQ(v, IsValidationEpisode(seed, e, 10));
        held += v;
      }
      EXPECT_EQ(held, 1) << "seed " << seed << " block " << block;
    }
  }
  int differ = 0;
  for (int e = 0; e < 200; ++e) differ += IsValidationEpisode(0, e, 10) != IsValidationEpisode(1, e, 10);
  EXPECT_GT(differ, 0) << "another seed holds out other episodes";
  EXPECT_FALSE(IsValidationEpisode(0, 3, 0));
  // Pinned values: a change to the split function would silently reshuffle datasets.
  std::vector<int> val;
  for (int e = 0; e < 30; ++e)
    if (IsValidationEpisode(0, e, 10)) val.push_back(e);
  EXPECT_EQ(val, (std::vector<int>{9, 11, 25}));
}

TEST(DatasetIndex, RoundTripsThroughJson) {
  const auto dir = sd_test::FreshDir("index");
  sd_test::WriteSmallDataset(dir, 2, 5);
  const DatasetIndex a = DatasetIndex::Load((dir / "index.json").string());
  EXPECT_EQ(a.episodes.size(), 2u);
  EXPECT_EQ(a.frames(), 10);
  EXPECT_EQ(a.frames_of("validation"), 5);
  a.Save((dir / "copy.json").string());
  const DatasetIndex b = DatasetIndex::Load((dir / "copy.json").string());
  EXPECT_EQ(a.ToJson(), b.ToJson());
  EXPECT_EQ(a.ToJson()["totals"]["frames"], 10);
}

}  // namespace
}  // namespace sd
