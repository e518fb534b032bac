#pragma once
// The one random-number type of the project. Every randomized algorithm takes an `Rng&` that the
// caller seeded; there is no global generator. The helpers below are written out (rather than
// std::uniform_*_distribution, whose output is implementation-defined) so that a seed gives the
// same stream with every standard library.
#include <cstdint>
#include <random>
#include <vector>

namespace m2m {

using Rng = std::mt19937_64;

// Uniform integer in [lo, hi] (inclusive), unbiased by rejection.
std::int64_t uniform_int(Rng& rng, std::int64_t lo, std::int64_t hi);

// A uniformly random permutation of `v` in place (Fisher-Yates, back to front).
void shuffle(std::vector<int>& v, Rng& rng);

// Uniform double in [0, 1).
double uniform_real(Rng& rng);

// A child seed for stream `stream` derived from `seed` (splitmix64), so that independent parts of
// one run (inventory, tasks, allocator) draw from separate, reproducible streams.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

}  // namespace m2m
