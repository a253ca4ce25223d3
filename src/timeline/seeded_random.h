// Numbers drawn from a seed, the same on every platform and standard library (the std::
// distributions are not specified bit for bit), so a seed gives the same video anywhere:
// natural blinks and idle motion (docs/contract.md, "Timeline").
#pragma once

#include <cstdint>

namespace omokage {

/// SplitMix64's output step: a well-mixed 64 bits from any 64 bits.
inline std::uint64_t MixBits(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// Uniform in [0, 1) from the top 53 bits.
inline double UniformOf(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

}  // namespace omokage
