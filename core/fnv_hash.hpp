// FNV-1a, 64 bit, over bytes: the project's one stable, platform-independent hash (run
// fingerprints, parameter hashes, cut-net cache names). Fnv1a(h, data, n) continues hash h
// over n more bytes; start from kFnv1aBasis.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sd {

inline constexpr std::uint64_t kFnv1aBasis = 14695981039346656037ull;

inline std::uint64_t Fnv1a(std::uint64_t h, const void* data, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  return h;
}

}  // namespace sd
