// Must not compile: core/ may include nothing of the project (DESIGN.md), so rl/ is not on
// sd_core's include path.
#include "rl/agent.hpp"
