// WorldState helpers.
#include "core/world_state.hpp"

#include <cmath>

namespace sd {

double EgoState::speed() const { return std::hypot(vx, vy); }  // m/s

}  // namespace sd
