#pragma once
// The MDM baseline: every segment on its own, all in one batch. Transitions jump.
#include "sampling/sampler.h"

namespace pcmdm {

class IndependentSampler : public Sampler {
 public:
  using Sampler::Sampler;
  torch::Tensor sample(X0Predictor& model, const ReverseProcess& reverse,
                       const std::vector<SegmentPlan>& segments, NoiseSource& noise) override;
  std::string name() const override { return "independent"; }
};

// Denoises a batch from x_T to x_0; `edit` may change x̂_0 before each step (inpainting, Eq. 8b).
using X0Edit = std::function<void(torch::Tensor& x0_hat)>;
torch::Tensor denoise(X0Predictor& model, const ReverseProcess& reverse, DenoiserInput input,
                      NoiseSource& noise, const X0Edit& edit, const std::function<void()>& on_step);

// The condition of one segment: its prompt, and the past frames when the network has a past
// encoder (`past` undefined = a segment with no past: X^h = ∅).
DenoiserInput segment_input(const X0Predictor& model, torch::Tensor x_T, const torch::Tensor& text_emb,
                            const torch::Tensor& past);

}  // namespace pcmdm
