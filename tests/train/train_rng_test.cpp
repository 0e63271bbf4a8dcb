#include "train/train_rng.h"

#include <gtest/gtest.h>

#include <vector>

namespace pcmdm {
namespace {

TEST(TrainRng, MatchesXoshiro256StarStarReferenceOutputs) {
  // The first outputs of xoshiro256** from the state {1, 2, 3, 4}: the first two follow by hand
  // (rotl(2 * 5, 7) * 9 = 11520; then s[1] = 0), the others are the published reference values.
  TrainRng rng = TrainRng::from_state({1, 2, 3, 4});
  EXPECT_EQ(rng.next(), 11520u);
  EXPECT_EQ(rng.next(), 0u);
  EXPECT_EQ(rng.next(), 1509978240u);
  EXPECT_EQ(rng.next(), 1215971899390074240u);
}

TEST(TrainRng, SavedStateContinuesTheSameSequence) {
  TrainRng a(42);
  for (int i = 0; i < 5; ++i) a.next();
  TrainRng b = TrainRng::from_state(a.state());
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next(), b.next());
}

TEST(TrainRng, BelowIsUniformOverItsRange) {
  TrainRng rng(7);
  std::vector<int> counts(10, 0);
  const int n = 100000;
  for (int i = 0; i < n; ++i) ++counts[rng.below(10)];
  for (int c : counts) EXPECT_NEAR(c, n / 10, 400);  // ~4.2 sigma of a binomial(1e5, 0.1)
}

TEST(TrainRng, AllZeroStateIsRefused) { EXPECT_ANY_THROW(TrainRng::from_state({0, 0, 0, 0})); }

}  // namespace
}  // namespace pcmdm
