#pragma once
// Past Inpainting Sampling (paper Eq. 8): segment i is lengthened by k frames in front; at every
// step the first k frames of its x̂_0 are overwritten by the last k frames of segment i-1
// (m ⊙ X^ref + (1 - m) ⊙ x̂_0), and the k extra frames are removed at the end.
#include "sampling/sampler.h"

namespace pcmdm {

class InpaintingSampler : public Sampler {
 public:
  using Sampler::Sampler;
  torch::Tensor sample(X0Predictor& model, const ReverseProcess& reverse, const Plan& plan,
                       NoiseSource& noise) override;
  // The first k frames of each later segment's final sample, before they were removed: equal to
  // the known frames they were inpainted from (kept for tests and diagnostics).
  const std::vector<torch::Tensor>& inpainted_prefixes() const { return inpainted_prefixes_; }

 private:
  std::vector<torch::Tensor> inpainted_prefixes_;
};

// Eq. 8b: x̂_0 <- m ⊙ X^ref + (1 - m) ⊙ x̂_0, with m = 1 on the first known_frames.size(1) frames.
void overwrite_known_frames(torch::Tensor& x0_hat, const torch::Tensor& known_frames);

}  // namespace pcmdm
