// A seeded random source whose streams are the same on every platform:
// std::mt19937_64 is fully specified by the standard, the distributions built on
// it here are written out (std's distributions differ between libraries).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace zsn {

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  double Uniform() { return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // An integer in [lo, hi].
  int Int(int lo, int hi) { return lo + static_cast<int>(Uniform() * (hi - lo + 1)); }
  bool Bernoulli(double p) { return Uniform() < p; }
  // An index drawn with the given non-negative weights (not all zero).
  size_t Pick(const std::vector<double>& weights) {
    double total = 0.0;
    for (double w : weights) total += w;
    double u = Uniform() * total;
    for (size_t i = 0; i < weights.size(); ++i) {
      if (u < weights[i]) return i;
      u -= weights[i];
    }
    return weights.size() - 1;
  }
  uint64_t Next() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace zsn
