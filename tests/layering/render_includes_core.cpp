// Must compile: render/ may include core/ (the control for the probes that must fail).
#include "core/geometry.hpp"
#include "render/bev/bev_spec.hpp"
