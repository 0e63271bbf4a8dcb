#include "train/adamw.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pcmdm {
namespace {

torch::Tensor param(std::vector<float> v) { return torch::tensor(v, torch::kFloat64).requires_grad_(true); }

void set_grad(torch::Tensor& p, std::vector<float> g) { p.mutable_grad() = torch::tensor(g, torch::kFloat64); }

TEST(AdamW, FirstStepMovesEachWeightByLrTimesSignOfGradient) {
  // k = 1: m_hat = g, v_hat = g^2, so the step is lr * g / (|g| + eps).
  torch::Tensor p = param({1.0f, -2.0f, 0.5f});
  AdamWOptions o;
  o.lr = 0.1;
  AdamW adam({{"w", p}}, o);
  set_grad(p, {0.5f, -4.0f, 1e-3f});
  adam.step();
  EXPECT_NEAR(p[0].item<double>(), 1.0 - 0.1 * 0.5 / (0.5 + 1e-8), 1e-12);
  EXPECT_NEAR(p[1].item<double>(), -2.0 + 0.1 * 4.0 / (4.0 + 1e-8), 1e-12);
  EXPECT_NEAR(p[2].item<double>(), 0.5 - 0.1 * 1e-3 / (1e-3 + 1e-8), 1e-9);
  EXPECT_EQ(adam.state().at("w").step, 1);
}

TEST(AdamW, SecondStepFollowsBiasCorrectedMomentsAndDecoupledDecay) {
  torch::Tensor p = param({2.0f});
  AdamWOptions o;
  o.lr = 0.01;
  o.weight_decay = 0.5;
  AdamW adam({{"w", p}}, o);
  double w = 2.0, m = 0, v = 0;
  const double grads[2] = {1.0, -3.0};
  for (int k = 1; k <= 2; ++k) {
    set_grad(p, {float(grads[k - 1])});
    adam.step();
    const double g = grads[k - 1];
    w *= 1 - 0.01 * 0.5;
    m = 0.9 * m + 0.1 * g;
    v = 0.999 * v + 0.001 * g * g;
    w -= 0.01 / (1 - std::pow(0.9, k)) * m / (std::sqrt(v) / std::sqrt(1 - std::pow(0.999, k)) + 1e-8);
  }
  EXPECT_NEAR(p.item<double>(), w, 1e-12);
  EXPECT_NEAR(adam.state().at("w").exp_avg.item<double>(), m, 1e-12);
  EXPECT_NEAR(adam.state().at("w").exp_avg_sq.item<double>(), v, 1e-12);
}

TEST(AdamW, ParameterWithoutGradientIsLeftAlone) {
  torch::Tensor a = param({1.0f}), b = param({3.0f});
  AdamW adam({{"a", a}, {"b", b}}, AdamWOptions{});
  set_grad(a, {1.0f});
  adam.step();
  EXPECT_EQ(b.item<double>(), 3.0);
  EXPECT_EQ(adam.state().count("b"), 0u);
  adam.zero_grad();
  EXPECT_FALSE(a.grad().defined());
}

}  // namespace
}  // namespace pcmdm
