// Atomic file writes: write to a temporary file in the same folder, flush, then rename
// over the target, so a crash never leaves a half-written result.
#pragma once

#include <string>

namespace sd {

void WriteFileAtomic(const std::string& path, const std::string& content);

}  // namespace sd
