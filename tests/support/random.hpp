// Seeded random numbers shared by the tests of every layer (fixed seeds: failures reproduce).
#pragma once

#include <random>

namespace allgrasp::test {

using Rng = std::mt19937_64;

inline double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline int uniform_int(Rng& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

}  // namespace allgrasp::test
