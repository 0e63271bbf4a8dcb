// The streaming step against the samplers it is built from, and its revision crossfade.
#include "serve/segment_continuation.h"

#include <gtest/gtest.h>

#include "diffusion/gaussian_diffusion.h"
#include "sampling/guided_denoiser.h"
#include "sampling/inpainting_sampler.h"
#include "sampling/sampler_registry.h"
#include "tiny_model.h"
#include "util/error.h"

namespace pcmdm {
namespace {

// x̂_0 = c everywhere: the final sample is then known in closed form.
class ConstantPredictor : public X0Predictor {
 public:
  ConstantPredictor(int dim, float c) : dim_(dim), c_(c) {}
  torch::Tensor predict_x0(const DenoiserInput& in, int64_t) override {
    ++network_calls_;
    return torch::full_like(in.x_t, c_);
  }
  int past_frames() const override { return 0; }
  int feature_dim() const override { return dim_; }
  int text_dim() const override { return 4; }
  torch::Device device() const override { return torch::kCPU; }

 private:
  int dim_;
  float c_;
};

struct TinyNetwork {
  MotionModel model = testing::tiny_model();
  GaussianDiffusion diffusion = GaussianDiffusion::cosine(1000, 6, torch::kCPU);
  AncestralReverse reverse{diffusion};
  GuidedDenoiser denoiser{model.denoiser, diffusion, 2.0};
  torch::Tensor walk, turn;
  TinyNetwork() {
    torch::InferenceMode inference;
    auto e = model.text_encoder->encode({"walk forward", "turn left"});
    walk = e[0], turn = e[1];
  }
};

TEST(SegmentContinuation, TwoAppendsEqualTheInpaintingSamplerOverTheStream) {
  torch::InferenceMode inference;
  TinyNetwork n;
  ContinuationOptions options;  // past + k = 2
  NoiseSource noise(42, torch::kCPU);
  auto first = continue_canvas(n.denoiser, n.reverse, {}, n.walk, 20, options, noise);
  auto second = continue_canvas(n.denoiser, n.reverse, first.canvas, n.turn, 25, options, noise);

  SamplerOptions sampler_options;
  sampler_options.inpaint_frames = 2;
  InpaintingSampler sampler(sampler_options);
  NoiseSource same_noise(42, torch::kCPU);
  auto whole = sampler.sample(n.denoiser, n.reverse, {{n.walk, 20}, {n.turn, 25}}, same_noise);
  ASSERT_EQ(second.canvas.sizes(), whole.sizes());
  EXPECT_TRUE(torch::equal(second.canvas, whole));
  EXPECT_EQ(second.first_changed_frame, 20);
}

TEST(SegmentContinuation, WithoutInpaintingItIsTheAutoregressiveSampler) {
  torch::InferenceMode inference;
  TinyNetwork n;
  ContinuationOptions options;
  options.inpaint_frames = 0;
  NoiseSource noise(3, torch::kCPU);
  auto first = continue_canvas(n.denoiser, n.reverse, {}, n.walk, 18, options, noise);
  auto second = continue_canvas(n.denoiser, n.reverse, first.canvas, n.turn, 16, options, noise);
  const auto sampler = make_sampler("autoregressive", SamplerOptions{});
  NoiseSource same_noise(3, torch::kCPU);
  auto whole = sampler->sample(n.denoiser, n.reverse, {{n.walk, 18}, {n.turn, 16}}, same_noise);
  EXPECT_TRUE(torch::equal(second.canvas, whole));
}

TEST(SegmentContinuation, InpaintedFramesEqualTheLastFramesSoFarAndEarlierFramesStay) {
  torch::InferenceMode inference;
  TinyNetwork n;
  ContinuationOptions options;
  options.inpaint_frames = 4;
  NoiseSource noise(5, torch::kCPU);
  auto first = continue_canvas(n.denoiser, n.reverse, {}, n.walk, 20, options, noise);
  auto second = continue_canvas(n.denoiser, n.reverse, first.canvas, n.turn, 15, options, noise);
  ASSERT_EQ(second.canvas.size(0), 35);
  EXPECT_TRUE(torch::equal(second.known_frames, first.canvas.narrow(0, 16, 4)));
  EXPECT_TRUE(torch::equal(second.inpainted_prefix, second.known_frames));  // Eq. 8, exactly
  EXPECT_TRUE(torch::equal(second.canvas.narrow(0, 0, 20), first.canvas));
}

TEST(SegmentContinuation, RevisedFramesCrossfadeFromWhatWasShownToTheNewPrediction) {
  torch::InferenceMode inference;
  auto diffusion = GaussianDiffusion::cosine(1000, 5, torch::kCPU);
  AncestralReverse reverse(diffusion);
  ConstantPredictor model(3, 2.0f);
  ContinuationOptions options;
  options.inpaint_frames = 1;
  options.revise_frames = 3;
  NoiseSource noise(1, torch::kCPU);
  auto canvas = torch::zeros({6, 3});  // the motion so far: all zeros
  auto c = continue_canvas(model, reverse, canvas, torch::zeros({4}), 4, options, noise);
  // At t = 0 the sample is x̂_0: frames 0..2 stay 0, frames 3..5 are w * 2 with w = 1/4, 2/4, 3/4,
  // the 4 new frames are the prediction 2.
  ASSERT_EQ(c.canvas.size(0), 10);
  EXPECT_EQ(c.first_changed_frame, 3);
  const float expected[10] = {0, 0, 0, 0.5f, 1.0f, 1.5f, 2, 2, 2, 2};
  for (int t = 0; t < 10; ++t)
    for (int d = 0; d < 3; ++d) EXPECT_FLOAT_EQ(c.canvas[t][d].item<float>(), expected[t]) << "frame " << t;
}

TEST(SegmentContinuation, RevisionWeightsRiseEvenlyBetweenOldAndNew) {
  EXPECT_DOUBLE_EQ(revision_weight(0, 1), 0.5);
  EXPECT_DOUBLE_EQ(revision_weight(0, 3), 0.25);
  EXPECT_DOUBLE_EQ(revision_weight(2, 3), 0.75);
}

TEST(SegmentContinuation, RefusesToReviseMoreThanTheMotionSoFar) {
  torch::InferenceMode inference;
  auto diffusion = GaussianDiffusion::cosine(1000, 2, torch::kCPU);
  AncestralReverse reverse(diffusion);
  ConstantPredictor model(3, 1.0f);
  ContinuationOptions options;
  options.inpaint_frames = 2;
  options.revise_frames = 3;
  NoiseSource noise(1, torch::kCPU);
  EXPECT_THROW(continue_canvas(model, reverse, torch::zeros({4, 3}), torch::zeros({4}), 4, options, noise), Error);
}

}  // namespace
}  // namespace pcmdm
