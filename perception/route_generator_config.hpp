// RouteConfig: the `model:` keys of the desired-route generator (RouteTask,
// route_generator.hpp), read from a model config object and written into its checkpoint's
// record, and the geometry of the route channel the generator reads and writes (its own
// bev_size and bev_pixels_per_meter: the default 192 px at 5 px/m, or e.g. 96 px at 2.5 px/m,
// ROACH's layout scaled as ScaledBevSpec does, so both cover 38.4 m).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "render/bev/bev_spec.hpp"

namespace sd {

// The `model:` keys of the route generator (every one optional; JsonConfig refuses others).
struct RouteConfig {
  int bev_size = 192;                        // px, side of the (square) road/lane input and route output
  double bev_pixels_per_meter = 5.0;         // px/m of that channel
  int d_model = 64;                          // token width
  int heads = 4;                             // attention heads (divides d_model)
  int self_layers = 1;                       // self-attention blocks over the BEV tokens
  int cross_layers = 2;                      // cross-attention blocks, BEV tokens -> waypoint tokens
  std::vector<int> channels = {16, 32, 64};  // encoder widths, one per level; each level halves
  int input_stride = 4;                      // the network works at bev_size / input_stride px (48: a 12x12 grid)
  double target_scale_m = 20.0;              // m, waypoint and token coordinates are divided by this
  double pos_weight = 1.0;                   // BCE weight of route pixels
  double dice_weight = 0.0;                  // weight of the soft-dice term added to the BCE
  double target_noise_m = 0.5;               // m, std of Gaussian noise on the waypoints in training
  double shift_m = 0.0;                      // m, max random lateral/longitudinal shift of the whole scene in training
  double threshold = 0.5;                    // probability at or above which a pixel is route
};

// Reads RouteConfig from a model config object, refusing unknown keys and bad values
// (ConfigError naming `source` and the key).
RouteConfig ReadRouteConfig(const nlohmann::json& config, const std::string& source);
nlohmann::json RouteConfigJson(const RouteConfig& c);

// The BEV geometry of the model's channel: ROACH's layout at bev_size and bev_pixels_per_meter
// (ScaledBevSpec; the default config gives DefaultBevSpec's 192 px at 5 px/m).
BevSpec RouteBevSpec(const RouteConfig& c);

}  // namespace sd
