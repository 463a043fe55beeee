#include "rl/observation.hpp"

namespace sd {

const std::vector<std::string>& ChannelKeyOrder() {
  static const std::vector<std::string> order = {"road", "route", "lane", "vehicles", "pedestrians", "stop_zone"};
  return order;
}

}  // namespace sd
