// Must not compile: sumo_bridge/ may include core/ only.
#include "render/bev/bev_spec.hpp"
