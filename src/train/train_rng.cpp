#include "train/train_rng.h"

#include "util/error.h"

namespace pcmdm {

uint64_t splitmix64(uint64_t& x) {
  uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

TrainRng::TrainRng(uint64_t seed) {
  for (auto& w : s_) w = splitmix64(seed);
}

TrainRng TrainRng::from_state(const State& state) {
  if (state[0] == 0 && state[1] == 0 && state[2] == 0 && state[3] == 0)
    fail_input("random state", "all-zero xoshiro state (not a saved state)");
  TrainRng r;
  r.s_ = state;
  return r;
}

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t TrainRng::next() {
  const uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

uint64_t TrainRng::below(uint64_t n) {
  if (n == 0) fail_internal("TrainRng::below(0)");
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;  // reject the biased tail
  uint64_t x;
  do x = next();
  while (x >= limit);
  return x % n;
}

double TrainRng::uniform() { return double(next() >> 11) * 0x1.0p-53; }

}  // namespace pcmdm
