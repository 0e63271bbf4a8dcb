// Where a frame-to-frame flicker can come from (docs/QUALITY.md "The flicker"): not from the
// schedule or the reverse process. They act on every frame alike, so what comes out is what the
// denoiser's x̂_0 lets through: a denoiser that keeps only the slow part of its input gives smooth
// samples, and one that copies its input gives white noise's statistics, never the more-than-white
// alternation (zigzag up to 0.997) of the shipped model, whose x̂_0 ignores x_t (bench/flicker_probe).
#include <gtest/gtest.h>

#include <cmath>

#include "diffusion/gaussian_diffusion.h"
#include "sampling/denoise_loop.h"
#include "sampling/noise.h"
#include "sampling/reverse_process.h"

namespace pcmdm {
namespace {

// sum max(0, -a_t a_{t+1}) / sum |a_t| |a_{t+1}| over the second differences a of every channel of
// x [T, D]: white noise 0.925 (the second differences of white noise have correlation -2/3),
// a pure period-2 signal 1, smooth motion near 0.
double zigzag(const torch::Tensor& x) {
  const int64_t n = x.size(0) - 2;
  const torch::Tensor a = x.narrow(0, 2, n) - 2 * x.narrow(0, 1, n) + x.narrow(0, 0, n);
  const torch::Tensor p = a.narrow(0, 0, n - 1) * a.narrow(0, 1, n - 1);
  return (-p).clamp_min(0).sum().item<double>() / p.abs().sum().item<double>();
}

// x̂_0 = filter(x_t) / sqrt(abar_t): `width` 1 copies the input; wider averages neighbouring frames.
class FilterPredictor : public X0Predictor {
 public:
  FilterPredictor(const GaussianDiffusion& d, int width) : d_(d), width_(width) {}
  torch::Tensor predict_x0(const DenoiserInput& in, int64_t step) override {
    ++network_calls_;
    torch::Tensor x = in.x_t / std::sqrt(d_.schedule().alphas_cumprod[size_t(step)]);
    if (width_ > 1) {
      const torch::Tensor padded = torch::cat({x.narrow(1, 0, 1).expand({-1, width_ / 2, -1}), x,
                                               x.narrow(1, x.size(1) - 1, 1).expand({-1, width_ / 2, -1})},
                                              1);
      x = padded.unfold(1, width_, 1).mean(-1);
    }
    return x;
  }
  int past_frames() const override { return 0; }
  int feature_dim() const override { return 16; }
  int text_dim() const override { return 4; }
  torch::Device device() const override { return torch::kCPU; }

 private:
  const GaussianDiffusion& d_;
  int width_;
};

double sample_zigzag(int steps, int width) {
  const GaussianDiffusion diffusion = GaussianDiffusion::cosine(1000, steps, torch::kCPU);
  AncestralReverse reverse(diffusion);
  FilterPredictor model(diffusion, width);
  NoiseSource noise(3, torch::kCPU);
  DenoiserInput in{noise.randn({4, 90, 16}), torch::zeros({4, 4}), {}, {}, {}};
  const torch::Tensor x0 = denoise(model, reverse, in, noise, nullptr, [] {});
  double z = 0;
  for (int64_t b = 0; b < 4; ++b) z += zigzag(x0[b]) / 4;
  return z;
}

TEST(Flicker, WhiteNoiseAndAPeriodTwoSignalBracketTheMeasure) {
  torch::manual_seed(0);
  EXPECT_NEAR(zigzag(torch::randn({5000, 4})), 0.925, 0.01);
  const torch::Tensor alternating = torch::arange(90).remainder(2).to(torch::kFloat32).view({90, 1});
  EXPECT_NEAR(zigzag(alternating), 1.0, 1e-9);
}

TEST(Flicker, TheReverseProcessAddsNoAlternationOfItsOwn) {
  for (int steps : {20, 1000}) {
    EXPECT_NEAR(sample_zigzag(steps, 1), 0.925, 0.02) << steps << " steps, copying denoiser";
    EXPECT_LT(sample_zigzag(steps, 5), 0.6) << steps << " steps, smoothing denoiser";
  }
}

}  // namespace
}  // namespace pcmdm
