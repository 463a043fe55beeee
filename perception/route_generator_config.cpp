#include "perception/route_generator_config.hpp"

#include "core/config_error.hpp"
#include "perception/json_config.hpp"

namespace sd {
using nlohmann::json;

RouteConfig ReadRouteConfig(const json& config, const std::string& source) {
  RouteConfig c;
  JsonConfig j(config, source);
  j.Read("bev_size", c.bev_size);
  j.Read("bev_pixels_per_meter", c.bev_pixels_per_meter);
  j.Read("d_model", c.d_model);
  j.Read("heads", c.heads);
  j.Read("self_layers", c.self_layers);
  j.Read("cross_layers", c.cross_layers);
  j.Read("channels", c.channels);
  j.Read("input_stride", c.input_stride);
  j.Read("target_scale_m", c.target_scale_m);
  j.Read("pos_weight", c.pos_weight);
  j.Read("dice_weight", c.dice_weight);
  j.Read("target_noise_m", c.target_noise_m);
  j.Read("shift_m", c.shift_m);
  j.Read("threshold", c.threshold);
  j.RejectUnused();
  auto fail = [&](const std::string& key, const std::string& what, const std::string& hint) {
    throw ConfigError(source, j.Path(key), what, hint);
  };
  if (c.bev_size < 16 || c.bev_size > 1024)
    fail("bev_size", "expected a side of 16 to 1024 px, got " + std::to_string(c.bev_size),
         "192 (5 px/m) or 96 (2.5 px/m): the observation's bev.size");
  if (!(c.bev_pixels_per_meter > 0) || 8.0 * c.bev_pixels_per_meter >= c.bev_size)
    fail("bev_pixels_per_meter",
         "expected a positive resolution that puts the ego (8 m above the bottom edge) inside the " +
             std::to_string(c.bev_size) + " px channel",
         "5 at bev_size 192, 2.5 at 96 (38.4 m either way)");
  if (c.d_model < 1) fail("d_model", "expected a positive integer, got " + std::to_string(c.d_model), "e.g. 64");
  if (c.heads < 1 || c.d_model % c.heads != 0)
    fail("heads",
         "expected a positive divisor of d_model " + std::to_string(c.d_model) + ", got " + std::to_string(c.heads),
         "e.g. 4");
  if (c.self_layers < 0) fail("self_layers", "expected 0 or more", "e.g. 1");
  if (c.cross_layers < 1)
    fail("cross_layers", "expected 1 or more (the waypoints reach the map only through them)", "e.g. 2");
  if (c.input_stride != 1 && c.input_stride != 2 && c.input_stride != 4)
    fail("input_stride", "expected 1, 2 or 4, got " + std::to_string(c.input_stride), "4 works at 48x48 px");
  if (c.bev_size % c.input_stride != 0)
    fail("input_stride", "expected a divisor of bev_size " + std::to_string(c.bev_size), "2 or 4");
  const int size = c.bev_size / c.input_stride;
  if (c.channels.empty() || c.channels.size() > 8 || (size % (1 << (c.channels.size() - 1))) != 0)
    fail("channels",
         "expected 1 to 8 widths, with " + std::to_string(size) +
             " px (bev_size / input_stride) divisible by 2^(levels - 1)",
         "e.g. [16, 32, 64] (a 12x12 token grid at bev_size 192, input_stride 4)");
  for (int ch : c.channels)
    if (ch < 1) fail("channels", "expected positive widths", "e.g. [16, 32, 64]");
  if (!(c.target_scale_m > 0)) fail("target_scale_m", "expected a positive number of metres", "e.g. 20");
  if (!(c.pos_weight > 0)) fail("pos_weight", "expected a positive weight", "1 weighs route and background alike");
  if (!(c.dice_weight >= 0)) fail("dice_weight", "expected 0 or more", "0 is plain BCE");
  if (!(c.target_noise_m >= 0)) fail("target_noise_m", "expected 0 or more metres", "e.g. 0.5");
  if (!(c.shift_m >= 0)) fail("shift_m", "expected 0 or more metres", "e.g. 1");
  if (!(c.threshold > 0 && c.threshold < 1)) fail("threshold", "expected a probability in (0, 1)", "e.g. 0.5");
  return c;
}

json RouteConfigJson(const RouteConfig& c) {
  return {{"bev_size", c.bev_size},
          {"bev_pixels_per_meter", c.bev_pixels_per_meter},
          {"d_model", c.d_model},
          {"heads", c.heads},
          {"self_layers", c.self_layers},
          {"cross_layers", c.cross_layers},
          {"channels", c.channels},
          {"input_stride", c.input_stride},
          {"target_scale_m", c.target_scale_m},
          {"pos_weight", c.pos_weight},
          {"dice_weight", c.dice_weight},
          {"target_noise_m", c.target_noise_m},
          {"shift_m", c.shift_m},
          {"threshold", c.threshold}};
}

BevSpec RouteBevSpec(const RouteConfig& c) { return ScaledBevSpec(c.bev_size, c.bev_pixels_per_meter); }

}  // namespace sd
