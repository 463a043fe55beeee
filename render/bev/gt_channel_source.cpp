#include "render/bev/gt_channel_source.hpp"

#include <cstring>
#include <stdexcept>

#include "core/config_error.hpp"

namespace sd {
namespace {

struct KeyPlanes {
  const char* key;
  int first, count;
};
constexpr KeyPlanes kKeys[] = {
    {"road", bev::kRoad, 1},
    {"lane", bev::kLane, 1},
    {"route", bev::kRoute, 1},
    {"vehicles", bev::kVehicles, bev::kHistory},
    {"pedestrians", bev::kPedestrians, bev::kHistory},
    {"stop_zone", bev::kStopLines, bev::kHistory},
};

class GtSource final : public ChannelSource {
 public:
  GtSource(std::string key, int first, int count, bool binary, std::shared_ptr<BevRasterizer> r)
      : key_(std::move(key)), first_(first), count_(count), binary_(binary), r_(std::move(r)) {}

  const std::string& key() const override { return key_; }
  int num_planes() const override { return count_; }
  void Observe(const TickContext& ctx) override { r_->Observe(ctx); }
  void Reset() override { r_->Reset(); }

  void Fill(const TickContext& ctx, std::uint8_t* planes, int height, int width) override {
    const BevSpec& spec = r_->spec();
    if (height != spec.height || width != spec.width)
      throw std::invalid_argument("GtSource(" + key_ + "): plane size " + std::to_string(height) + "x" +
                                  std::to_string(width) + " does not match the BEV spec");
    const std::size_t P = static_cast<std::size_t>(spec.plane_size());
    if (binary_) {
      for (int k = 0; k < count_; ++k) std::memset(planes + k * P, r_->RedLightAffected(k) ? 255 : 0, P);
      return;
    }
    const std::uint8_t* src = r_->Planes(ctx);
    std::memcpy(planes, src + first_ * P, count_ * P);
  }

 private:
  std::string key_;
  int first_, count_;
  bool binary_;
  std::shared_ptr<BevRasterizer> r_;
};

}  // namespace

std::unique_ptr<ChannelSource> MakeGtChannelSource(const std::string& key, const std::string& source_name,
                                                   std::shared_ptr<BevRasterizer> rasterizer) {
  if (!rasterizer) throw std::invalid_argument("MakeGtChannelSource: rasterizer is null");
  for (const KeyPlanes& k : kKeys) {
    if (key != k.key) continue;
    const bool is_stop = key == "stop_zone";
    if (source_name == "gt") return std::make_unique<GtSource>(key, k.first, k.count, false, std::move(rasterizer));
    if (is_stop && source_name == "gt_binary")
      return std::make_unique<GtSource>(key, k.first, k.count, true, std::move(rasterizer));
    throw ConfigError("", key, "unknown ground-truth source '" + source_name + "' for channel '" + key + "'",
                      is_stop ? "allowed: gt, gt_binary" : "allowed: gt");
  }
  throw ConfigError("", key, "unknown channel key '" + key + "'",
                    "allowed: road, lane, route, vehicles, pedestrians, stop_zone");
}

}  // namespace sd
