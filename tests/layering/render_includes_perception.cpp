// Must not compile: render/ may include core/ only.
#include "perception/target_heatmap.hpp"
