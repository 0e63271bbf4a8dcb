#pragma once
// Classifier-free guidance (Eq. 5) on x0 predictions: x̂_0 = uncond + s (cond - uncond).
// Both branches go through the network in ONE forward call (a batch of 2B rows). Only the text is
// dropped in the unconditional branch; past frames stay (as in the authors' code).
#include "diffusion/gaussian_diffusion.h"
#include "model/denoiser.h"
#include "sampling/x0_predictor.h"

namespace pcmdm {

class GuidedDenoiser : public X0Predictor {
 public:
  GuidedDenoiser(Denoiser network, const GaussianDiffusion& diffusion, double guidance_scale);

  torch::Tensor predict_x0(const DenoiserInput& in, int64_t step) override;
  int past_frames() const override;
  int feature_dim() const override;
  int text_dim() const override;
  torch::Device device() const override;
  double guidance_scale() const { return guidance_scale_; }

 private:
  Denoiser network_;
  const GaussianDiffusion& diffusion_;
  double guidance_scale_;
};

}  // namespace pcmdm
