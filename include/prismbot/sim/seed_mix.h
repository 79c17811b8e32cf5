// SplitMix64's finaliser: turns nearby seeds (1, 2, 3 ...) into unrelated
// 64-bit states, so each run, floor and family member draws its own numbers.
#pragma once

#include <cstdint>

namespace prismbot {
namespace sim {

inline std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace sim
}  // namespace prismbot
