#include "sumo_bridge/town_loader.hpp"

#include <atomic>
#include <filesystem>
#include <map>
#include <mutex>
#include <system_error>

#include "sumo_bridge/net_reader.hpp"

namespace sd {
namespace {

namespace fs = std::filesystem;

// The one process-wide table of loaded towns (read-only models; weak, so a town no env uses
// is freed).
struct TownCache {
  std::mutex mutex;
  std::map<std::string, std::weak_ptr<const TownModel>> towns;
  std::atomic<long> reads{0};
};

TownCache& Cache() {
  static TownCache cache;
  return cache;
}

// canonical path | size | mtime, or the path as given when the file cannot be inspected
// (ReadSumoNet then reports the problem).
std::string CacheKey(const std::string& net_file) {
  std::error_code ec;
  const fs::path canonical = fs::canonical(net_file, ec);
  if (ec) return net_file;
  const auto size = fs::file_size(canonical, ec);
  const auto mtime = fs::last_write_time(canonical, ec).time_since_epoch().count();
  return canonical.string() + "|" + std::to_string(size) + "|" + std::to_string(mtime);
}

}  // namespace

std::shared_ptr<const TownModel> LoadTown(const std::string& net_file) {
  TownCache& cache = Cache();
  const std::string key = CacheKey(net_file);
  std::lock_guard<std::mutex> lock(cache.mutex);
  if (auto town = cache.towns[key].lock()) return town;
  auto town = std::make_shared<const TownModel>(ReadSumoNet(net_file), net_file);
  ++cache.reads;
  cache.towns[key] = town;
  return town;
}

long TownReads() { return Cache().reads.load(); }

}  // namespace sd
