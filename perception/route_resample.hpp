// RouteResample: how a route model's channel (its RouteBevSpec) maps onto an observation's BEV
// of another resolution that covers the same metres with the ego at the same place (e.g. a
// model at 96 px / 2.5 px/m in a 192 px / 5 px/m env, or the reverse), by an integer factor.
// Inputs go to the model's grid, its logits back to the observation's:
//   obs finer (factor k):   road/lane: a model pixel is set when any of its k x k observation
//                           pixels is (max pool); logits: bilinear upsampling (align_corners false).
//   obs coarser (factor k): road/lane: each observation pixel repeated k x k (nearest);
//                           logits: the mean of each k x k block (average pool).
// Anything else (other metres, another ego place, a non-integer factor) is refused.
#pragma once

#include <torch/torch.h>

#include <string>

#include "render/bev/bev_spec.hpp"

namespace sd {

struct RouteResample {
  int model_size = 0;  // px, side of the model's channel
  int obs_size = 0;    // px, side of the observation's channel
  bool identity() const { return model_size == obs_size; }
};

// The mapping of `model` onto `obs`; ConfigError naming `key` (e.g. observation.route) and both
// geometries when they cannot be mapped.
RouteResample PlanRouteResample(const BevSpec& model, const BevSpec& obs, const std::string& key);

// (N, C, obs, obs) 0/1 planes -> (N, C, model, model) 0/1 planes.
torch::Tensor RouteInputToModel(const torch::Tensor& planes, const RouteResample& r);
// (N, 1, model, model) logits -> (N, 1, obs, obs) logits.
torch::Tensor RouteLogitsToObservation(const torch::Tensor& logits, const RouteResample& r);

// Max pool by an integer factor (a k x k block is set when any of its pixels is): the rule by
// which the route model's training downsamples the dataset's road, lane and route planes.
torch::Tensor OrPool(const torch::Tensor& planes, int factor);

}  // namespace sd
