#include "perception/route_resample.hpp"

#include <cmath>
#include <cstdio>

#include "core/config_error.hpp"

namespace sd {
namespace F = torch::nn::functional;

namespace {

std::string Describe(const BevSpec& s) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%dx%d px at %g px/m (ego %g m above the bottom, %g m from the left)", s.width,
                s.height, s.pixels_per_meter, s.ego_from_bottom / s.pixels_per_meter, s.ego_col / s.pixels_per_meter);
  return buf;
}

bool Close(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(a)); }

// Same metres covered and the ego at the same place in metres.
bool SameFootprint(const BevSpec& a, const BevSpec& b) {
  const double pa = a.pixels_per_meter, pb = b.pixels_per_meter;
  return Close(a.width / pa, b.width / pb) && Close(a.height / pa, b.height / pb) &&
         Close(a.ego_col / pa, b.ego_col / pb) && Close(a.ego_from_bottom / pa, b.ego_from_bottom / pb);
}

}  // namespace

RouteResample PlanRouteResample(const BevSpec& model, const BevSpec& obs, const std::string& key) {
  const int big = std::max(model.width, obs.width), small = std::min(model.width, obs.width);
  const bool square = model.width == model.height && obs.width == obs.height;
  if (!square || !SameFootprint(model, obs) || small <= 0 || big % small != 0)
    throw ConfigError("", key,
                      "the route model works on a " + Describe(model) + " BEV; the observation's is " + Describe(obs) +
                          " (it can be resampled only by an integer factor over the same metres)",
                      "set bev.size and bev.pixels_per_meter to the model's, or retrain the route model with "
                      "model.bev_size and model.bev_pixels_per_meter of the observation");
  return {model.width, obs.width};
}

torch::Tensor OrPool(const torch::Tensor& planes, int factor) {
  if (factor == 1) return planes;
  return F::max_pool2d(planes, F::MaxPool2dFuncOptions(factor));
}

torch::Tensor RouteInputToModel(const torch::Tensor& planes, const RouteResample& r) {
  if (r.identity()) return planes;
  if (r.obs_size > r.model_size) return OrPool(planes, r.obs_size / r.model_size);
  const std::int64_t k = r.model_size / r.obs_size;
  return planes.repeat_interleave(k, 2).repeat_interleave(k, 3);
}

torch::Tensor RouteLogitsToObservation(const torch::Tensor& logits, const RouteResample& r) {
  if (r.identity()) return logits;
  if (r.obs_size < r.model_size) return F::avg_pool2d(logits, F::AvgPool2dFuncOptions(r.model_size / r.obs_size));
  return F::interpolate(logits, F::InterpolateFuncOptions()
                                    .size(std::vector<std::int64_t>{r.obs_size, r.obs_size})
                                    .mode(torch::kBilinear)
                                    .align_corners(false));
}

}  // namespace sd
