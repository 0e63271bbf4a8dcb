// The forward process, posterior and DDIM step on a 4-step schedule with hand-computed numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "diffusion/gaussian_diffusion.h"

namespace pcmdm {
namespace {

// Tests run on the CPU unless PCMDM_TEST_DEVICE=cuda names an available GPU.
torch::Device test_device() {
  const char* d = std::getenv("PCMDM_TEST_DEVICE");
  if (d && std::string(d) == "cuda" && torch::cuda::is_available()) return torch::kCUDA;
  return torch::kCPU;
}

// betas 0.1..0.4: alphas = 0.9, 0.8, 0.7, 0.6; alphas_cumprod = 0.9, 0.72, 0.504, 0.3024.
GaussianDiffusion four_steps() { return GaussianDiffusion(make_schedule({0.1, 0.2, 0.3, 0.4}), test_device()); }

torch::Tensor full(double v, std::vector<int64_t> shape = {2, 3, 5}) {
  return torch::full(shape, v, torch::TensorOptions().dtype(torch::kFloat32).device(test_device()));
}

double max_abs(const torch::Tensor& a) { return a.abs().max().item<double>(); }

TEST(GaussianDiffusion, QSampleScalesDataAndNoisePerRow) {
  const GaussianDiffusion d = four_steps();
  const torch::Tensor t = torch::tensor({0, 2}, torch::kInt64);
  // x0 = 1, eps = 0: the mean sqrt(ac_t); x0 = 0, eps = 1: the standard deviation sqrt(1 - ac_t).
  const torch::Tensor mean = d.q_sample(full(1.0), t, full(0.0)).cpu();
  const torch::Tensor stdev = d.q_sample(full(0.0), t, full(1.0)).cpu();
  EXPECT_NEAR(mean[0].max().item<double>(), std::sqrt(0.9), 1e-7);
  EXPECT_NEAR(mean[1].min().item<double>(), std::sqrt(0.504), 1e-7);
  EXPECT_NEAR(stdev[0].max().item<double>(), std::sqrt(0.1), 1e-7);
  EXPECT_NEAR(stdev[1].min().item<double>(), std::sqrt(1 - 0.504), 1e-7);
  EXPECT_EQ(d.q_sample(full(1.0), t, full(0.0)).scalar_type(), torch::kFloat32);
}

TEST(GaussianDiffusion, PosteriorMeanIsBayesRuleOfTheTwoGaussians) {
  // q(x_{t-1} | x_0) = N(sqrt(ac_prev) x_0, 1 - ac_prev), q(x_t | x_{t-1}) = N(sqrt(a_t) x_{t-1}, b_t):
  // precision = 1 / (1 - ac_prev) + a_t / b_t, mean = var (sqrt(ac_prev) x_0 / (1 - ac_prev) + sqrt(a_t) x_t / b_t).
  const GaussianDiffusion d = four_steps();
  const double ac_prev = 0.72, a = 0.7, b = 0.3, x0 = 0.8, xt = -1.3;
  const double var = 1.0 / (1.0 / (1.0 - ac_prev) + a / b);
  const double mean = var * (std::sqrt(ac_prev) * x0 / (1.0 - ac_prev) + std::sqrt(a) * xt / b);
  const torch::Tensor got = d.posterior_mean(full(xt), full(x0), 2);
  EXPECT_NEAR(got.min().item<double>(), mean, 1e-6);
  EXPECT_NEAR(got.max().item<double>(), mean, 1e-6);
  EXPECT_NEAR(d.schedule().posterior_variance[2], var, 1e-15);
}

TEST(GaussianDiffusion, SamplePosteriorWithZeroNoiseIsThePosteriorMean) {
  const GaussianDiffusion d = four_steps();
  const torch::Tensor x_t = torch::randn({2, 3, 5}).to(test_device());
  const torch::Tensor x0 = torch::randn({2, 3, 5}).to(test_device());
  for (int64_t t = 1; t < 4; ++t)
    EXPECT_TRUE(torch::equal(d.sample_posterior(x_t, x0, t, torch::zeros_like(x_t)), d.posterior_mean(x_t, x0, t)));
  // unit noise adds the standard deviation sqrt(beta~_t)
  const torch::Tensor step = d.sample_posterior(full(0.0), full(0.0), 3, full(1.0));
  EXPECT_NEAR(step.max().item<double>(), std::sqrt(0.4 * 0.496 / 0.6976), 1e-6);
}

TEST(GaussianDiffusion, LastStepReturnsThePredictionExactlyWithoutNoise) {
  const GaussianDiffusion d = four_steps();
  const torch::Tensor x_t = torch::randn({2, 3, 5}).to(test_device());
  const torch::Tensor x0 = torch::randn({2, 3, 5}).to(test_device());
  EXPECT_TRUE(torch::equal(d.sample_posterior(x_t, x0, 0, torch::randn_like(x_t)), x0));
  EXPECT_TRUE(torch::equal(d.ddim_step(x_t, x0, 0, torch::randn_like(x_t), 1.0), x0));
}

TEST(GaussianDiffusion, EpsFromX0InvertsQSample) {
  const GaussianDiffusion d = four_steps();
  const torch::Tensor x0 = torch::randn({1, 4, 6}).to(test_device());
  const torch::Tensor eps = torch::randn({1, 4, 6}).to(test_device());
  for (int64_t t = 0; t < 4; ++t) {
    const torch::Tensor x_t = d.q_sample(x0, torch::tensor({t}), eps);
    EXPECT_LT(max_abs(d.eps_from_x0(x_t, x0, t) - eps), 1e-5) << "t = " << t;
  }
}

TEST(GaussianDiffusion, DdimWithEtaZeroOnTheTrueX0LandsOnTheSameNoisePath) {
  // x_t = sqrt(ac_t) x0 + sqrt(1 - ac_t) eps  ->  x_{t-1} = sqrt(ac_{t-1}) x0 + sqrt(1 - ac_{t-1}) eps
  const GaussianDiffusion d = four_steps();
  const torch::Tensor x0 = torch::randn({2, 3, 5}).to(test_device());
  const torch::Tensor eps = torch::randn({2, 3, 5}).to(test_device());
  for (int64_t t = 1; t < 4; ++t) {
    const torch::Tensor x_t = d.q_sample(x0, torch::full({2}, t, torch::kInt64), eps);
    const torch::Tensor want = d.q_sample(x0, torch::full({2}, t - 1, torch::kInt64), eps);
    EXPECT_LT(max_abs(d.ddim_step(x_t, x0, t, {}, 0.0) - want), 1e-5) << "t = " << t;
  }
}

TEST(GaussianDiffusion, DdimWithEtaOneHasThePosteriorVariance) {
  // sigma^2 = (1 - ac_prev) / (1 - ac_t) (1 - ac_t / ac_prev) = beta~_t
  const GaussianDiffusion d = four_steps();
  const torch::Tensor x_t = full(0.3), x0 = full(-0.2);
  const torch::Tensor diff = d.ddim_step(x_t, x0, 2, full(1.0), 1.0) - d.ddim_step(x_t, x0, 2, full(0.0), 1.0);
  EXPECT_NEAR(diff.max().item<double>(), std::sqrt(0.3 * 0.28 / 0.496), 1e-6);
  EXPECT_NEAR(diff.min().item<double>(), std::sqrt(0.3 * 0.28 / 0.496), 1e-6);
}

TEST(GaussianDiffusion, RespacedStepsMapToTheOriginalTimesteps) {
  const GaussianDiffusion d = GaussianDiffusion::cosine(1000, 50, test_device());
  EXPECT_EQ(d.num_timesteps(), 50);
  EXPECT_EQ(d.model_timestep(1), 20);
  const torch::Tensor m = d.model_timesteps(torch::tensor({0, 1, 49})).cpu();
  EXPECT_EQ(m[0].item<int64_t>(), 0);
  EXPECT_EQ(m[1].item<int64_t>(), 20);
  EXPECT_EQ(m[2].item<int64_t>(), 999);
  const GaussianDiffusion ddim = GaussianDiffusion::cosine(1000, 50, test_device(), true);
  EXPECT_EQ(ddim.model_timestep(49), 980);
  // a respaced marginal is the original one: ac'[1] = ac[20]
  const GaussianDiffusion full_t = GaussianDiffusion::cosine(1000, 1000, test_device());
  EXPECT_NEAR(d.schedule().alphas_cumprod[1], full_t.schedule().alphas_cumprod[20], 1e-15);
}

}  // namespace
}  // namespace pcmdm
