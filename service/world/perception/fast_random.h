// FastRandom: a small, fast pseudo-random generator (xoshiro256++, seeded
// through SplitMix64) for the perception filters' hypotheses.
//
// The ball tracker draws several uniforms for each of its hundreds of
// hypotheses in every decision; std::mt19937 with
// std::uniform_real_distribution (two 32-bit draws per double) took 7 % of
// the brain's CPU samples in a match (session 18, perf over a running
// brain).
// FastRandom is a UniformRandomBitGenerator (so the <random> distributions
// take it) with Uniform01() (53 random bits in [0, 1)) and Below(n) (in
// [0, n)) on top. The
// sequence is fixed by the seed. Not for cryptography. Thread-safety: none.
#ifndef SS2D_SERVICE_WORLD_PERCEPTION_FAST_RANDOM_H_
#define SS2D_SERVICE_WORLD_PERCEPTION_FAST_RANDOM_H_

#include <cstddef>
#include <cstdint>
#include <limits>

namespace ss2d {

class FastRandom {
 public:
  using result_type = uint64_t;

  explicit FastRandom(uint64_t seed) {
    for (uint64_t& s : s_) {
      // SplitMix64: spreads any seed (0 included) over the whole state.
      seed += 0x9e3779b97f4a7c15ULL;
      uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      s = z ^ (z >> 31);
    }
  }

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }

  result_type operator()() {
    const uint64_t result = Rotl(s_[0] + s_[3], 23) + s_[0];
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1).
  double Uniform01() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }

  // Uniform in [0, n) for n >= 1 (by the remainder: a bias under
  // n / 2^64).
  size_t Below(size_t n) { return static_cast<size_t>((*this)() % n); }

 private:
  static uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  uint64_t s_[4];
};

}  // namespace ss2d

#endif  // SS2D_SERVICE_WORLD_PERCEPTION_FAST_RANDOM_H_
