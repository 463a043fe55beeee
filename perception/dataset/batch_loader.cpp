#include "perception/dataset/batch_loader.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <random>

#include "perception/dataset/camera_codec.hpp"
#include "perception/dataset/dataset_error.hpp"
#include "perception/dataset/dataset_split.hpp"

namespace sd {

BatchLoader::BatchLoader(const DatasetReader& reader, BatchLoaderOptions options) : reader_(reader), opt_(options) {
  opt_.batch_size = std::max(1, opt_.batch_size);
  opt_.prefetch = std::max(1, opt_.prefetch);
}

BatchLoader::~BatchLoader() { Stop(); }

void BatchLoader::Stop() {
  {
    std::lock_guard<std::mutex> lock(m_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(m_);
  queue_.clear();
  stop_ = false;
  producing_ = false;
}

std::vector<std::int64_t> BatchLoader::Order(int epoch) const {
  std::vector<std::int64_t> order = opt_.subset;
  if (order.empty()) {
    order.resize(static_cast<std::size_t>(reader_.size()));
    std::iota(order.begin(), order.end(), 0);
  }
  if (opt_.shuffle) {
    std::mt19937_64 rng(SplitMix64(opt_.seed * 1000003ULL + static_cast<std::uint64_t>(epoch)));
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);  // Fisher-Yates
  }
  return order;
}

std::int64_t BatchLoader::batches_per_epoch() const {
  const std::int64_t n = opt_.subset.empty() ? reader_.size() : static_cast<std::int64_t>(opt_.subset.size());
  const std::int64_t b = opt_.batch_size;
  return opt_.drop_last ? n / b : (n + b - 1) / b;
}

void BatchLoader::StartEpoch(int epoch, std::int64_t first_batch) {
  Stop();
  {
    std::lock_guard<std::mutex> lock(m_);
    producing_ = true;
  }
  std::vector<std::int64_t> order = Order(epoch);
  const std::size_t pos = std::min(order.size(), static_cast<std::size_t>(std::max<std::int64_t>(0, first_batch)) *
                                                     static_cast<std::size_t>(opt_.batch_size));
  thread_ = std::thread(&BatchLoader::Produce, this, std::move(order), pos);
}

bool BatchLoader::Assemble(const std::vector<std::int64_t>& order, std::size_t& pos, Batch& b) {
  b = Batch{};
  while (b.size < opt_.batch_size && pos < order.size()) {
    DatasetFrame f;
    const std::int64_t g = order[pos++];
    try {
      reader_.Read(g, f, opt_.with_bev, opt_.decode_cameras);
    } catch (const DatasetError& e) {
      reader_.Report(std::string(e.what()) + " (frame " + std::to_string(g) + " skipped)");
      continue;
    }
    const EpisodeMeta& meta = reader_.episode_meta(reader_.Locate(g).first);
    if (opt_.decode_cameras) {
      const std::size_t img = static_cast<std::size_t>(meta.camera_width) * meta.camera_height * 3;
      const std::size_t at = b.rgb.size();
      b.rgb.resize(at + img * f.jpeg.size());
      bool ok = true;
      for (std::size_t k = 0; k < f.jpeg.size() && ok; ++k)
        ok = DecodeJpeg(f.jpeg[k], meta.camera_width, meta.camera_height, b.rgb.data() + at + k * img);
      if (!ok) {
        b.rgb.resize(at);
        reader_.Report(meta.network + " episode " + std::to_string(meta.episode) + ": frame " + std::to_string(g) +
                       " has an undecodable camera image (skipped)");
        continue;
      }
    }
    b.index.push_back(g);
    b.bev.insert(b.bev.end(), f.bev.begin(), f.bev.end());
    b.measurements.insert(b.measurements.end(), f.measurements.begin(), f.measurements.end());
    b.target_ego.insert(b.target_ego.end(), f.target_ego.begin(), f.target_ego.end());
    b.action.insert(b.action.end(), f.action.begin(), f.action.end());
    b.expert_action.insert(b.expert_action.end(), f.expert_action.begin(), f.expert_action.end());
    b.red_light.push_back(f.red_light);
    b.frames.push_back(std::move(f));
    ++b.size;
  }
  if (b.size == 0) return false;
  return !(opt_.drop_last && b.size < opt_.batch_size);
}

// `order` by value: the producer thread owns its copy while StartEpoch may build the next.
void BatchLoader::Produce(std::vector<std::int64_t> order,  // NOLINT(performance-unnecessary-value-param)
                          std::size_t pos) {
  while (true) {
    Batch b;
    const bool got = Assemble(order, pos, b);
    std::unique_lock<std::mutex> lock(m_);
    if (!got) break;
    cv_.wait(lock, [&] { return stop_ || static_cast<int>(queue_.size()) < opt_.prefetch; });
    if (stop_) break;
    queue_.push_back(std::move(b));
    cv_.notify_all();
    if (pos >= order.size()) break;
  }
  std::lock_guard<std::mutex> lock(m_);
  producing_ = false;
  cv_.notify_all();
}

bool BatchLoader::Next(Batch& batch) {
  std::unique_lock<std::mutex> lock(m_);
  cv_.wait(lock, [&] { return !queue_.empty() || !producing_; });
  if (queue_.empty()) return false;
  batch = std::move(queue_.front());
  queue_.pop_front();
  cv_.notify_all();
  return true;
}

}  // namespace sd
