// The metrics against closed forms and hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "eval/metrics.h"
#include "motion/rotation.h"

namespace pcmdm {
namespace {

torch::Tensor gaussian_sample(int64_t n, int64_t dim, uint64_t seed) {
  torch::manual_seed(seed);
  torch::Tensor mix = torch::randn({dim, dim}, torch::kFloat64);  // correlated, not isotropic
  return torch::randn({n, dim}, torch::kFloat64).matmul(mix) + 0.5;
}

TEST(Fid, SampleAgainstItselfIsZero) {
  const torch::Tensor a = gaussian_sample(2000, 6, 1);
  EXPECT_NEAR(frechet_distance(a, a), 0.0, 1e-8);
}

TEST(Fid, ShiftedSampleIsSquaredMeanDifference) {
  const torch::Tensor a = gaussian_sample(2000, 6, 2);
  const torch::Tensor delta = torch::tensor({1.0, -2.0, 0.5, 0.0, 3.0, 0.25}, torch::kFloat64);
  // equal covariances: the trace term vanishes, FID = |delta|^2 = 1 + 4 + 0.25 + 9 + 0.0625
  EXPECT_NEAR(frechet_distance(a, a + delta), 14.3125, 1e-7);
}

TEST(Fid, ScaledSampleMatchesClosedForm) {
  const torch::Tensor a = gaussian_sample(3000, 5, 3);
  const double c = 2.5;
  // S2 = c^2 S1, (S1 S2)^{1/2} = c S1: trace term (1 - c)^2 tr S1; mean term (1 - c)^2 |mu1|^2.
  const double tr_s1 = a.var(0, /*unbiased=*/true).sum().item<double>();
  const double mu_sq = a.mean(0).pow(2).sum().item<double>();
  const double expected = (1 - c) * (1 - c) * (tr_s1 + mu_sq);
  EXPECT_NEAR(frechet_distance(a, c * a), expected, 1e-7 * expected);
}

TEST(Fid, NonCommutingCovariancesMatchTwoByTwoClosedForm) {
  // S1 = diag(4, 1), S2 = rotation by 45 degrees of diag(9, 0): tr sqrt(S1 S2) by hand.
  // S2 = [[4.5, 4.5], [4.5, 4.5]]; S1 S2 = [[18, 18], [4.5, 4.5]], eigenvalues 0 and 22.5.
  const torch::Tensor s1 = torch::tensor({4.0, 0.0, 0.0, 1.0}, torch::kFloat64).view({2, 2});
  const torch::Tensor s2 = torch::tensor({4.5, 4.5, 4.5, 4.5}, torch::kFloat64).view({2, 2});
  const torch::Tensor zero = torch::zeros({2}, torch::kFloat64);
  EXPECT_NEAR(frechet_distance(zero, s1, zero, s2), 5.0 + 9.0 - 2.0 * std::sqrt(22.5), 1e-10);
}

TEST(RPrecision, PerfectlyMatchedEmbeddingsRetrieveTheirText) {
  torch::manual_seed(4);
  const torch::Tensor e = torch::randn({96, 8});
  const auto r = r_precision(e, e, 32, 3);
  ASSERT_EQ(r.size(), 3u);
  for (double v : r) EXPECT_DOUBLE_EQ(v, 1.0);
}

TEST(RPrecision, RandomEmbeddingsScoreChance) {
  torch::manual_seed(5);
  const torch::Tensor m = torch::randn({32 * 300, 16}), t = torch::randn({32 * 300, 16});
  const auto r = r_precision(m, t, 32, 3);
  EXPECT_NEAR(r[0], 1.0 / 32, 0.01);
  EXPECT_NEAR(r[1], 2.0 / 32, 0.012);
  EXPECT_NEAR(r[2], 3.0 / 32, 0.015);
}

TEST(RPrecision, IncompleteLastPoolIsLeftOut) {
  torch::manual_seed(6);
  torch::Tensor m = torch::randn({70, 4});
  torch::Tensor t = m.clone();
  t.slice(0, 64, 70).add_(100.0);  // rows 64..69 would all miss
  EXPECT_DOUBLE_EQ(r_precision(m, t, 32, 1)[0], 1.0);
}

TEST(RPrecision, IdenticalTextsInAPoolAreOneCandidate) {
  const torch::Tensor text = torch::tensor({0.0, 0.0, 10.0, 20.0}).view({4, 1});
  const torch::Tensor motion = torch::tensor({0.0, 0.0, 4.0, 20.0}).view({4, 1});
  // Row 2 (own text at distance 6) is beaten by the text "a" at distance 4: once with keys
  // (rank 2), twice without (rank 3).
  const auto keyed = r_precision(motion, text, 4, 3, {"a", "a", "b", "c"});
  EXPECT_DOUBLE_EQ(keyed[0], 0.75);
  EXPECT_DOUBLE_EQ(keyed[1], 1.0);
  const auto plain = r_precision(motion, text, 4, 3);
  EXPECT_DOUBLE_EQ(plain[1], 0.75);
  EXPECT_DOUBLE_EQ(plain[2], 1.0);
}

TEST(MultimodalDist, IsMeanRowDistance) {
  const torch::Tensor m = torch::tensor({0.0, 0.0, 1.0, 1.0}).view({2, 2});
  const torch::Tensor t = torch::tensor({3.0, 4.0, 1.0, 1.0}).view({2, 2});
  EXPECT_DOUBLE_EQ(multimodal_distance(m, t), 2.5);
}

TEST(Diversity, TwoClustersGiveHalfTheirDistanceAndIsSeeded) {
  torch::Tensor e = torch::zeros({4000, 1}, torch::kFloat64);
  e.slice(0, 0, 2000).add_(3.0);  // a random pair falls in different clusters half of the time
  EXPECT_NEAR(diversity(e, 4000, 7), 1.5, 0.12);
  EXPECT_DOUBLE_EQ(diversity(e, 300, 8), diversity(e, 300, 8));
  EXPECT_NE(diversity(e, 300, 8), diversity(e, 300, 9));
}

TEST(MeanInterval, IsMeanAndNinetyFivePercentHalfWidth) {
  const MeanInterval r = mean_interval({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(r.mean, 2.5);
  EXPECT_NEAR(r.interval, 1.96 * std::sqrt(1.25) / 2.0, 1e-12);
  EXPECT_EQ(r.count, 4);
}

// Three joints on a root moving along +X by `step` per frame.
JointTrack line_track(int frames, double step) {
  JointTrack t;
  t.n_frames = frames, t.n_joints = 3;
  t.xyz.resize(size_t(frames) * 9);
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < 3; ++j) {
      double* p = t.at(f, j);
      p[0] = step * f, p[1] = 1.0 + 0.3 * j, p[2] = 0.1 * j;
    }
  return t;
}

TEST(TransitionDistance, ContinuousLineGivesTheStepSize) {
  const JointTrack t = line_track(20, 0.05);
  const auto d = transition_distances(t, {0, 8, 13});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d[0], 0.05, 1e-12);
  EXPECT_NEAR(d[1], 0.05, 1e-12);
}

TEST(TransitionDistance, AlignmentUndoesTurnAndOffsetOfTheNextSegment) {
  JointTrack t = line_track(20, 0.05);
  const double theta = 1.2;
  const Mat3 turn = axis_rotation(1, theta);
  std::vector<double> heading(20, 0.0);
  for (int f = 10; f < 20; ++f) {
    heading[f] = theta;
    for (int j = 0; j < 3; ++j) {
      double* p = t.at(f, j);
      const Vec3 q = apply(turn, {p[0] - 0.3, p[1], p[2] + 0.7});
      p[0] = q[0] + 2.0, p[1] = q[1], p[2] = q[2] - 3.0;
    }
  }
  t.at(10, 2)[1] += 0.06;  // the pose itself changes at the cut: joint 2 rises by 6 cm
  EXPECT_GT(transition_distances(t, {0, 10})[0], 1.0);
  // Aligned, the root lands on the previous root: only the pose change is left, 0.06 / 3 joints.
  EXPECT_NEAR(aligned_transition_distances(t, {0, 10}, heading)[0], 0.02, 1e-12);
}

TEST(Jerk, CubicPolynomialHasConstantThirdDifference) {
  const double a = 0.01;
  JointTrack t;
  t.n_frames = 12, t.n_joints = 3;
  t.xyz.assign(size_t(12) * 9, 0.0);
  for (int f = 0; f < 12; ++f) {
    const double c = a * f * f * f;
    t.at(f, 0)[0] = c;                             // jerk 6a
    t.at(f, 1)[0] = 2 * c, t.at(f, 1)[2] = 2 * c;  // jerk L1 = 12a + 12a
    t.at(f, 2)[1] = 5.0 + 3.0 * f * f;             // quadratic: no jerk
  }
  const auto curve = jerk_curve(t, 2, 8);
  ASSERT_EQ(curve.size(), 5u);
  for (double v : curve) EXPECT_NEAR(v, 24 * a, 1e-9);
  EXPECT_NEAR(mean_jerk({t}), 24 * a, 1e-9);
}

TEST(Jerk, PeakAndAreaOfTheMeanCurve) {
  const TransitionJerk r = transition_jerk({{1, 2, 3}, {3, 2, 1}, {2, 5, 2}}, 1.5);
  ASSERT_EQ(r.mean_curve.size(), 3u);
  EXPECT_DOUBLE_EQ(r.peak_jerk, 3.0);  // mean curve {2, 3, 2}
  EXPECT_DOUBLE_EQ(r.area_under_jerk, 0.5 + 1.5 + 0.5);
  EXPECT_EQ(jerk_window_start(40, 30), 25);
}

}  // namespace
}  // namespace pcmdm
