// The schedule against hand-computed values and against the authors' own numbers (testvectors/).
#include <gtest/gtest.h>

#include <cmath>

#include "diffusion/gaussian_diffusion.h"
#include "io/npy.h"
#include "test_support.h"
#include "util/error.h"

namespace pcmdm {
namespace {

// betas 0.1..0.4: alphas_cumprod = 0.9, 0.72, 0.504, 0.3024.
const std::vector<double> kBetas4 = {0.1, 0.2, 0.3, 0.4};

TEST(Schedule, AlphasCumprodIsTheRunningProductOfOneMinusBeta) {
  const Schedule s = make_schedule(kBetas4);
  const std::vector<double> expect = {0.9, 0.72, 0.504, 0.3024};
  const std::vector<double> expect_prev = {1.0, 0.9, 0.72, 0.504};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(s.alphas_cumprod[i], expect[i], 1e-15);
    EXPECT_NEAR(s.alphas_cumprod_prev[i], expect_prev[i], 1e-15);
    EXPECT_EQ(s.timestep_map[i], int64_t(i));
  }
}

TEST(Schedule, PosteriorCoefficientsMatchHandComputedValues) {
  const Schedule s = make_schedule(kBetas4);
  // beta~_t = beta_t (1 - ac_{t-1}) / (1 - ac_t)
  EXPECT_EQ(s.posterior_variance[0], 0.0);
  EXPECT_NEAR(s.posterior_variance[1], 0.2 * 0.1 / 0.28, 1e-15);
  EXPECT_NEAR(s.posterior_variance[2], 0.3 * 0.28 / 0.496, 1e-15);
  EXPECT_NEAR(s.posterior_variance[3], 0.4 * 0.496 / 0.6976, 1e-15);
  // coef1 = beta_t sqrt(ac_{t-1}) / (1 - ac_t), coef2 = (1 - ac_{t-1}) sqrt(alpha_t) / (1 - ac_t)
  EXPECT_NEAR(s.posterior_mean_coef1[0], 1.0, 1e-15);  // 0.1 / (1 - 0.9) in doubles
  EXPECT_EQ(s.posterior_mean_coef2[0], 0.0);
  EXPECT_NEAR(s.posterior_mean_coef1[1], 0.2 * std::sqrt(0.9) / 0.28, 1e-15);
  EXPECT_NEAR(s.posterior_mean_coef2[1], 0.1 * std::sqrt(0.8) / 0.28, 1e-15);
  EXPECT_NEAR(s.posterior_mean_coef1[3], 0.4 * std::sqrt(0.504) / 0.6976, 1e-15);
  EXPECT_NEAR(s.posterior_mean_coef2[3], 0.496 * std::sqrt(0.6) / 0.6976, 1e-15);
  // log beta~_0 is clipped to log beta~_1
  EXPECT_NEAR(s.posterior_log_variance_clipped[0], std::log(1.0 / 14.0), 1e-14);
  EXPECT_NEAR(s.posterior_log_variance_clipped[2], std::log(0.084 / 0.496), 1e-14);
}

TEST(Schedule, RespacingKeepsTheMarginalsOfTheKeptSteps) {
  const Schedule s = respace(kBetas4, {3, 1});
  ASSERT_EQ(s.num_timesteps(), 2);
  EXPECT_EQ(s.timestep_map, (std::vector<int64_t>{1, 3}));
  EXPECT_NEAR(s.betas[0], 0.28, 1e-15);
  EXPECT_NEAR(s.betas[1], 1.0 - 0.3024 / 0.72, 1e-15);
  EXPECT_NEAR(s.alphas_cumprod[1], 0.3024, 1e-15);
}

TEST(SpaceTimesteps, RoundsStridesHalfToEvenAsPython) {
  // stride (10 - 1) / 2 = 4.5: Python's round(4.5) is 4
  EXPECT_EQ(space_timesteps(10, "3"), (std::vector<int64_t>{0, 4, 9}));
  // two sections of 5 steps: {0, 4} and 5 + {0, 2, 4}
  EXPECT_EQ(space_timesteps(10, "2,3"), (std::vector<int64_t>{0, 4, 5, 7, 9}));
  EXPECT_EQ(space_timesteps(10, "ddim5"), (std::vector<int64_t>{0, 2, 4, 6, 8}));
  EXPECT_EQ(space_timesteps(4, "4"), (std::vector<int64_t>{0, 1, 2, 3}));
}

TEST(SpaceTimesteps, RejectsSpecsThatCannotBeMet) {
  for (const char* spec : {"", "abc", "0", "11", "5x", "ddim7", "ddim", "2,,3"}) {
    try {
      space_timesteps(10, spec);
      ADD_FAILURE() << "accepted \"" << spec << "\"";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput) << spec;
    }
  }
}

TEST(CosineBetas, AreClippedAtMaxBetaAndIncrease) {
  const std::vector<double> b = cosine_betas(1000);
  ASSERT_EQ(b.size(), 1000u);
  EXPECT_EQ(b.back(), 0.999);
  for (size_t i = 1; i < b.size(); ++i) EXPECT_GE(b[i], b[i - 1]);
}

std::vector<double> load_column(const NpyArray& a, int col) {
  const std::vector<double> v = a.as_double();
  const int64_t cols = a.shape.at(1);
  std::vector<double> out;
  for (int64_t r = 0; r < a.shape[0]; ++r) out.push_back(v[size_t(r * cols + col)]);
  return out;
}

void expect_all_near(const std::vector<double>& got, const std::vector<double>& want, double tol,
                     const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  double worst = 0.0;
  for (size_t i = 0; i < got.size(); ++i) worst = std::max(worst, std::abs(got[i] - want[i]));
  EXPECT_LE(worst, tol) << what;
}

TEST(CosineSchedule, MatchesTheAuthorsT1000Schedule) {
  PCMDM_REQUIRE_SHARED(path, "testvectors/schedule_cosine_T1000.npy");
  const NpyArray ref = read_npy(path);
  ASSERT_EQ(ref.shape, (std::vector<int64_t>{1000, 6}));
  std::vector<int64_t> all(1000);
  for (int64_t i = 0; i < 1000; ++i) all[size_t(i)] = i;
  const Schedule s = respace(cosine_betas(1000), all);
  expect_all_near(s.betas, load_column(ref, 0), 1e-12, "betas");
  expect_all_near(s.alphas_cumprod, load_column(ref, 1), 1e-12, "alphas_cumprod");
  expect_all_near(s.posterior_variance, load_column(ref, 2), 1e-12, "posterior_variance");
  expect_all_near(s.posterior_log_variance_clipped, load_column(ref, 3), 1e-12, "log variance");
  expect_all_near(s.posterior_mean_coef1, load_column(ref, 4), 1e-12, "coef1");
  expect_all_near(s.posterior_mean_coef2, load_column(ref, 5), 1e-12, "coef2");
  // the raw betas differ from the respaced ones by rounding only (testvectors/README.md)
  expect_all_near(cosine_betas(1000), load_column(ref, 0), 1e-15, "raw betas");
  // rows quoted in the README
  EXPECT_NEAR(s.betas[0], 4.1284224821969140e-05, 1e-18);
  EXPECT_NEAR(s.posterior_log_variance_clipped[0], -1.0734082532465003e+01, 1e-12);
  EXPECT_NEAR(s.alphas_cumprod[999], 2.4287669070348567e-09, 1e-20);
  EXPECT_NEAR(s.posterior_mean_coef2[999], 3.1622699874134651e-02, 1e-15);
}

TEST(CosineSchedule, Respaced50MatchesTheAuthors) {
  PCMDM_REQUIRE_SHARED(dir, "testvectors");
  const std::vector<int64_t> steps = read_npy(dir + "/respaced_50.npy").as_int64();
  EXPECT_EQ(space_timesteps(1000, "50"), steps);
  const std::vector<double> betas = read_npy(dir + "/respaced_50_betas.npy").as_double();
  const GaussianDiffusion d = GaussianDiffusion::cosine(1000, 50, torch::kCPU);
  expect_all_near(d.schedule().betas, betas, 1e-12, "respaced betas");
  EXPECT_EQ(d.schedule().timestep_map, steps);
  EXPECT_EQ(space_timesteps(1000, "ddim50"), read_npy(dir + "/respaced_ddim50.npy").as_int64());
}

}  // namespace
}  // namespace pcmdm
