// SplitMix64 (Steele, Lea and Flood 2014; Vigna's reference constants): a fixed, portable
// generator, so seeded results (the `random` delay law, generated fleets) are the same on every
// platform and standard library, unlike std:: distributions.
#ifndef FORMATION_SRC_BASE_SPLIT_MIX64_H_
#define FORMATION_SRC_BASE_SPLIT_MIX64_H_

#include <cstdint>

namespace formation {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed = 0) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in [lo, hi): the top 53 bits as a double in [0, 1), scaled.
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(Next() >> 11) * 0x1.0p-53);
  }

 private:
  std::uint64_t state_;
};

}  // namespace formation

#endif  // FORMATION_SRC_BASE_SPLIT_MIX64_H_
