#pragma once
// The random stream of one run. Engine: xoshiro256** 1.0 (Blackman & Vigna,
// "Scrambled linear pseudorandom number generators", ACM TOMS 47(4), 2021),
// seeded through SplitMix64 (Steele, Lea & Flood, OOPSLA 2014) as its authors
// recommend. The transforms to uniform, integer and normal variates are our
// own, so a seed gives the same numbers with any standard library.
//
// Each run owns one Rng; it is never shared between runs or threads, and no
// optimiser draws numbers inside a parallel evaluation.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace optbench {

// SplitMix64 step: also used to derive independent seeds from identities.
inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    std::uint64_t sm = seed;
    for (auto& word : state_) word = splitmix64(sm);
  }

  std::uint64_t next_u64() { return step(state_[0], state_[1], state_[2], state_[3]); }

  // Uniform on [0, 1): the top 53 bits scaled by 2^-53.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

  // out[0..n) = uniforms on [0, 1) with 32-bit resolution, two per
  // generator output: out[2q] is the low 32 bits of the q-th next_u64()
  // scaled by 2^-32, out[2q + 1] its high 32 bits (for odd n the high half of
  // the last output is not used), so ceil(n / 2) steps of the generator. For
  // a comparison u < p that only needs P(u < p) = p within 2^-32, at half
  // the cost of n calls of uniform(). The state stays in locals for the
  // whole loop: through the member array, each step stores it and the next
  // loads it back, a store and a load on the generator's serial chain.
  void fill_uniform32(double* out, std::ptrdiff_t n) {
    std::uint64_t s0 = state_[0], s1 = state_[1], s2 = state_[2], s3 = state_[3];
    for (std::ptrdiff_t k = 0; k < n; k += 2) {
      const std::uint64_t result = step(s0, s1, s2, s3);
      out[k] = static_cast<double>(result & 0xFFFFFFFFULL) * 0x1.0p-32;
      if (k + 1 < n) out[k + 1] = static_cast<double>(result >> 32) * 0x1.0p-32;
    }
    state_ = {s0, s1, s2, s3};
  }

  // Uniform on [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  // Uniform integer in [0, n), n > 0, without modulo bias (Lemire,
  // "Fast random integer generation in an interval", ACM TOMACS 29(1), 2019).
  std::uint64_t below(std::uint64_t n) {
    __extension__ using u128 = unsigned __int128;  // GCC/Clang extension
    u128 m = static_cast<u128>(next_u64()) * n;
    auto low = static_cast<std::uint64_t>(m);
    if (low < n) {
      const std::uint64_t threshold = (0 - n) % n;
      while (low < threshold) {
        m = static_cast<u128>(next_u64()) * n;
        low = static_cast<std::uint64_t>(m);
      }
    }
    return static_cast<std::uint64_t>(m >> 64);
  }
  // Uniform index in [0, n) as a signed type, for Eigen indexing.
  long index(long n) { return static_cast<long>(below(static_cast<std::uint64_t>(n))); }

  // Standard normal by the Box–Muller transform (Box & Muller 1958), both
  // variates used. std::log/sqrt/cos/sin are correctly rounded enough on
  // glibc that this is reproducible on one platform; we document it as such.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 6.283185307179586476925 * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  // One xoshiro256** step on the four state words: returns the output and
  // advances the state.
  static std::uint64_t step(std::uint64_t& s0, std::uint64_t& s1, std::uint64_t& s2,
                            std::uint64_t& s3) {
    const std::uint64_t result = rotl(s1 * 5, 7) * 9;
    const std::uint64_t t = s1 << 17;
    s2 ^= s0;
    s3 ^= s1;
    s1 ^= s2;
    s0 ^= s3;
    s2 ^= t;
    s3 = rotl(s3, 45);
    return result;
  }
  std::array<std::uint64_t, 4> state_{};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace optbench
