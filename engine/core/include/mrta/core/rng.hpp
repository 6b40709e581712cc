#pragma once
// A small, portable, seedable RNG (xoshiro256**) so that results do not depend on the
// standard library's distributions, which differ between implementations.
#include <cstdint>

namespace mrta {

/// SplitMix64 step, used to expand seeds.
std::uint64_t splitmix64(std::uint64_t& state);

/// The seed of run `k` of a scenario with base seed `base`.
std::uint64_t run_seed(std::uint64_t base, std::uint64_t k);

/// xoshiro256** generator; each Simulation owns one.
class Rng {
 public:
  /// Seeds the four words of state from one seed through SplitMix64.
  explicit Rng(std::uint64_t seed);
  /// Next 64 random bits.
  std::uint64_t next();
  /// Uniform double in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform integer in [0, n), n > 0, without modulo bias.
  std::uint64_t below(std::uint64_t n);

 private:
  std::uint64_t s_[4];
};

}  // namespace mrta
