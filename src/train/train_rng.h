#pragma once
// The trainer's own random numbers (timesteps, phrasings, guidance dropout, torch seeds per step):
// xoshiro256** (Blackman and Vigna), seeded by splitmix64. Its four words are the whole state, saved
// in checkpoints, so a resumed run draws exactly what an uninterrupted one would, on any platform.
#include <array>
#include <cstdint>

namespace pcmdm {

class TrainRng {
 public:
  using State = std::array<uint64_t, 4>;

  explicit TrainRng(uint64_t seed = 0);
  static TrainRng from_state(const State& state);

  uint64_t next();             // 64 uniform bits
  uint64_t below(uint64_t n);  // uniform in 0..n-1 (n >= 1), no modulo bias
  double uniform();            // [0, 1), 53 bits
  bool bernoulli(double p) { return uniform() < p; }

  const State& state() const { return s_; }

 private:
  State s_{};
};

// splitmix64 step: a well-mixed 64-bit value from a counter (also used to derive sub-seeds).
uint64_t splitmix64(uint64_t& x);

}  // namespace pcmdm
