#include "render/bev/gt_channel_source.hpp"

#include <cstring>
#include <stdexcept>

namespace sd {
namespace {

// The first plane of each key in the rasterizer's 15 (its count is the key's gt planes).
int FirstPlane(ChannelKey key) {
  switch (key) {
    case ChannelKey::Road:
      return bev::kRoad;
    case ChannelKey::Lane:
      return bev::kLane;
    case ChannelKey::Route:
      return bev::kRoute;
    case ChannelKey::Vehicles:
      return bev::kVehicles;
    case ChannelKey::Pedestrians:
      return bev::kPedestrians;
    case ChannelKey::StopZone:
      return bev::kStopLines;
  }
  return 0;
}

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

std::unique_ptr<ChannelSource> MakeGtChannelSource(ChannelKey key, SourceKind source,
                                                   std::shared_ptr<BevRasterizer> rasterizer) {
  if (!rasterizer) throw std::invalid_argument("MakeGtChannelSource: rasterizer is null");
  const bool binary = source == SourceKind::GtBinary && key == ChannelKey::StopZone;
  if (source != SourceKind::Gt && !binary)
    throw std::invalid_argument(std::string("MakeGtChannelSource: '") + SourceKindName(source) +
                                "' is not a ground-truth source of '" + ChannelKeyName(key) + "'");
  return std::make_unique<GtSource>(ChannelKeyName(key), FirstPlane(key), SourcePlanes(key, source), binary,
                                    std::move(rasterizer));
}

}  // namespace sd
