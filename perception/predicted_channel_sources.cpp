#include "perception/predicted_channel_sources.hpp"

#include <cstring>
#include <stdexcept>

#include "core/config_error.hpp"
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

bool IsPredictedSource(const std::string& source) {
  return source == "predicted" || source == "heatmap" || source == "predicted_binary";
}

std::unique_ptr<ChannelSource> MakePredictedChannelSource(const std::string& key, const std::string& source,
                                                          std::shared_ptr<PerceptionStack> stack) {
  if (!stack) throw std::invalid_argument("MakePredictedChannelSource: stack is null");
  auto unknown = [&](const char* allowed) {
    return ConfigError("", "observation." + key, "unknown predicted source '" + source + "'",
                       std::string("allowed: ") + allowed);
  };
  auto bev = [&](const char* cls, Kind kind) {
    const int index = stack->UseBevClass(cls, key);
    return std::make_unique<PredictedSource>(key, kind, index, std::move(stack));
  };
  if (key == "road" || key == "lane") {
    if (source != "predicted") throw unknown("predicted (or gt, off)");
    return bev(key.c_str(), Kind::Static);
  }
  if (key == "vehicles" || key == "pedestrians") {
    if (source != "predicted") throw unknown("predicted (or gt, off)");
    return bev(key == "vehicles" ? "vehicle" : "pedestrian", Kind::History);
  }
  if (key == "route") {
    if (source == "predicted") {
      stack->UseRouteModel(key);
      return std::make_unique<PredictedSource>(key, Kind::Route, -1, std::move(stack));
    }
    if (source == "heatmap") {
      stack->UseHeatmap(key);
      return std::make_unique<PredictedSource>(key, Kind::Heatmap, -1, std::move(stack));
    }
    throw unknown("predicted, heatmap (or gt, off)");
  }
  if (key == "stop_zone") {
    if (source != "predicted_binary") throw unknown("predicted_binary (or gt, gt_binary, off)");
    stack->UseStopModel(key);
    return std::make_unique<PredictedSource>(key, Kind::Stop, -1, std::move(stack));
  }
  throw ConfigError("", "observation." + key, "unknown channel key '" + key + "'",
                    "allowed: road, lane, route, vehicles, pedestrians, stop_zone");
}

}  // namespace sd
