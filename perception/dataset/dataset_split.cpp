#include "perception/dataset/dataset_split.hpp"

namespace sd {

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

bool IsValidationEpisode(std::uint64_t seed, int episode, int validation_every) {
  if (validation_every <= 0 || episode < 0) return false;
  if (validation_every == 1) return true;
  const auto every = static_cast<std::uint64_t>(validation_every);
  const std::uint64_t block = static_cast<std::uint64_t>(episode) / every;
  const std::uint64_t chosen = SplitMix64(SplitMix64(seed ^ 0x5b1e7a11ULL) + block) % every;
  return static_cast<std::uint64_t>(episode) % every == chosen;
}

}  // namespace sd
