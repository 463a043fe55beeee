#include "perception/predicted_channel_sources.hpp"

#include <cstring>
#include <stdexcept>

#include "render/bev/bev_spec.hpp"

namespace sd {
namespace {

enum class Kind { Static, History, Route, Heatmap, Stop };

class PredictedSource final : public ChannelSource {
 public:
  PredictedSource(std::string key, Kind kind, int cls, std::shared_ptr<PerceptionStack> stack)
      : key_(std::move(key)), kind_(kind), cls_(cls), stack_(std::move(stack)) {}

  const std::string& key() const override { return key_; }
  int num_planes() const override { return kind_ == Kind::History || kind_ == Kind::Stop ? bev::kHistory : 1; }
  void Observe(const TickContext& ctx) override { stack_->Observe(ctx); }
  void Reset() override { stack_->Reset(); }

  void Fill(const TickContext& ctx, std::uint8_t* planes, int height, int width) override {
    const BevSpec& spec = stack_->spec();
    if (height != spec.height || width != spec.width)
      throw std::invalid_argument("PredictedSource(" + key_ + "): plane size " + std::to_string(height) + "x" +
                                  std::to_string(width) + " does not match the BEV spec");
    stack_->Observe(ctx);  // no-op when this tick is observed already
    switch (kind_) {
      case Kind::Static:
        stack_->FillBevPlane(cls_, planes);
        break;
      case Kind::History:
        stack_->FillBevHistory(cls_, planes);
        break;
      case Kind::Route:
        stack_->FillRoute(ctx, planes);
        break;
      case Kind::Heatmap:
        stack_->FillHeatmap(planes);
        break;
      case Kind::Stop: {
        const std::size_t P = static_cast<std::size_t>(spec.plane_size());
        for (int k = 0; k < bev::kHistory; ++k) std::memset(planes + k * P, stack_->StopAffected(k) ? 255 : 0, P);
        break;
      }
    }
  }

 private:
  std::string key_;
  Kind kind_;
  int cls_;
  std::shared_ptr<PerceptionStack> stack_;
};

}  // namespace

std::unique_ptr<ChannelSource> MakePredictedChannelSource(ChannelKey key, SourceKind source,
                                                          std::shared_ptr<PerceptionStack> stack) {
  if (!stack) throw std::invalid_argument("MakePredictedChannelSource: stack is null");
  if (!IsPredicted(source) || !SourceAllowed(key, source))
    throw std::invalid_argument(std::string("MakePredictedChannelSource: '") + SourceKindName(source) +
                                "' is not a predicted source of '" + ChannelKeyName(key) + "'");
  const std::string name = ChannelKeyName(key);
  auto bev = [&](const char* cls, Kind kind) {
    const int index = stack->UseBevClass(cls, name);
    return std::make_unique<PredictedSource>(name, kind, index, std::move(stack));
  };
  switch (key) {
    case ChannelKey::Road:
      return bev("road", Kind::Static);
    case ChannelKey::Lane:
      return bev("lane", Kind::Static);
    case ChannelKey::Vehicles:
      return bev("vehicle", Kind::History);
    case ChannelKey::Pedestrians:
      return bev("pedestrian", Kind::History);
    case ChannelKey::Route:
      if (source == SourceKind::Heatmap) {
        stack->UseHeatmap(name);
        return std::make_unique<PredictedSource>(name, Kind::Heatmap, -1, std::move(stack));
      }
      stack->UseRouteModel(name);
      return std::make_unique<PredictedSource>(name, Kind::Route, -1, std::move(stack));
    case ChannelKey::StopZone:
      stack->UseStopModel(name);
      return std::make_unique<PredictedSource>(name, Kind::Stop, -1, std::move(stack));
  }
  throw std::invalid_argument("MakePredictedChannelSource: unknown key");
}

}  // namespace sd
