// StudyFingerprint: what makes two `sumodrive study` invocations the same study, hashed as
// experiments/run_fingerprint.* hashes a batch: every cell's name, derived configs (as
// canonical JSON, paths resolved), agent spec and checkpoint bytes, and the program version.
// study.json records it; --resume into a folder with another one exits 2.
#pragma once

#include <string>
#include <vector>

#include "experiments/study_cell_config.hpp"
#include "experiments/study_config.hpp"

namespace sd {

// 16 hex digits (StableHash).
std::string StudyFingerprint(const StudyConfig& study, const std::vector<PreparedCell>& cells);

}  // namespace sd
