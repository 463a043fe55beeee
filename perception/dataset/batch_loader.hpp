// BatchLoader: training batches from a DatasetReader, assembled on a background thread while
// the trainer works on the previous ones. Each epoch visits every frame once, in an order
// shuffled from (seed, epoch) (or in order), packed into contiguous arrays ready for
// torch::from_blob. A frame that turns out unreadable is reported through the reader and
// replaced by the next one in the order, never a crash.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "perception/dataset/dataset_reader.hpp"

namespace sd {

struct BatchLoaderOptions {
  int batch_size = 32;
  bool shuffle = true;
  std::uint64_t seed = 0;
  bool drop_last = false;      // drop an epoch's last, smaller batch
  bool with_bev = true;        // fill Batch::bev
  bool decode_cameras = true;  // fill Batch::rgb (JPEG decoded)
  int prefetch = 2;            // batches assembled ahead
  // Frames an epoch visits (global indices; empty = every frame), e.g. every k-th frame.
  std::vector<std::int64_t> subset;
};

struct Batch {
  int size = 0;
  std::vector<std::int64_t> index;           // (B) global frame indices
  std::vector<std::uint8_t> bev;             // (B, planes, height, width)
  std::vector<std::uint8_t> rgb;             // (B, cameras, height, width, 3)
  std::vector<float> measurements;           // (B, 6)
  std::vector<float> target_ego;             // (B, 5, 2) m, ego frame
  std::vector<float> action, expert_action;  // (B, 2)
  std::vector<std::uint8_t> red_light;       // (B)
  std::vector<DatasetFrame> frames;          // (B) every field, images still JPEG
};

class BatchLoader {
 public:
  BatchLoader(const DatasetReader& reader, BatchLoaderOptions options);
  ~BatchLoader();
  BatchLoader(const BatchLoader&) = delete;
  BatchLoader& operator=(const BatchLoader&) = delete;

  // Starts (or restarts) epoch `epoch` on the background thread, from its batch `first_batch`
  // (a resumed run skips the batches it has already trained on without reading them).
  void StartEpoch(int epoch, std::int64_t first_batch = 0);
  // The next batch of the epoch; false once the epoch is exhausted.
  bool Next(Batch& batch);
  // The frame order of an epoch (what the thread follows).
  std::vector<std::int64_t> Order(int epoch) const;
  std::int64_t batches_per_epoch() const;

 private:
  void Produce(std::vector<std::int64_t> order, std::size_t pos);
  bool Assemble(const std::vector<std::int64_t>& order, std::size_t& pos, Batch& b);
  void Stop();

  const DatasetReader& reader_;
  BatchLoaderOptions opt_;
  std::thread thread_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<Batch> queue_;
  bool producing_ = false, stop_ = false;
};

}  // namespace sd
