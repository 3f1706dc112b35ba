#pragma once
// Seeded randomness that gives the same numbers on every platform:
// std::mt19937_64 is fully specified by the standard, but the standard
// distributions and std::shuffle are not, so draws go through these.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace ig {

// splitmix64's finaliser: decorrelates the streams derived from one seed
// (seed ^ index would give neighbouring generators similar starts).
inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Uniform integer in [0, n), n >= 1, without modulo bias (rejection).
inline uint64_t uniform_below(std::mt19937_64& rng, uint64_t n) {
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  uint64_t x;
  do x = rng();
  while (x >= limit);
  return x % n;
}

// Fisher-Yates shuffle of v.
template <typename T>
void seeded_shuffle(std::vector<T>& v, std::mt19937_64& rng) {
  for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[uniform_below(rng, i)]);
}

// The generator's whole state as text (the standard's stream format), to
// store in a checkpoint and restore exactly.
std::string rng_state(const std::mt19937_64& rng);
// Throws ig::Error naming `where` if the text is not a generator state.
void restore_rng_state(std::mt19937_64& rng, const std::string& state, const std::string& where);

}  // namespace ig
