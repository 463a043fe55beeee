// The train/validation split of the driving dataset, decided per episode: in every block of
// `validation_every` consecutive episodes, one, chosen by the collection seed, is held out.
// A pure function of (seed, episode), so it never changes when a collection is resumed or
// extended, and it holds out exactly 1/validation_every of the episodes of each full block.
#pragma once

#include <cstdint>

namespace sd {

// SplitMix64: the seed mixer used to derive the dataset's per-episode seeds.
std::uint64_t SplitMix64(std::uint64_t x);
// True when `episode` is a validation episode (validation_every <= 0: none is).
bool IsValidationEpisode(std::uint64_t seed, int episode, int validation_every);

}  // namespace sd
