#pragma once
// One reverse step x_t -> x_{t-1} given x̂_0: ancestral DDPM (posterior q(x_{t-1} | x_t, x̂_0),
// fixed small variance) or DDIM. Samplers only ever call step(); the schedule (1000 steps or a
// respaced one) lives in the GaussianDiffusion.
#include <memory>
#include <string>

#include "diffusion/gaussian_diffusion.h"
#include "sampling/noise.h"

namespace pcmdm {

class ReverseProcess {
 public:
  virtual ~ReverseProcess() = default;
  virtual torch::Tensor step(const torch::Tensor& x_t, const torch::Tensor& x0_hat, int64_t t,
                             NoiseSource& noise) const = 0;
  virtual const GaussianDiffusion& diffusion() const = 0;
  int num_steps() const { return diffusion().num_timesteps(); }
};

class AncestralReverse : public ReverseProcess {
 public:
  explicit AncestralReverse(const GaussianDiffusion& d) : diffusion_(d) {}
  torch::Tensor step(const torch::Tensor& x_t, const torch::Tensor& x0_hat, int64_t t,
                     NoiseSource& noise) const override {
    return diffusion_.sample_posterior(x_t, x0_hat, t, noise.randn(x_t.sizes()));
  }
  const GaussianDiffusion& diffusion() const override { return diffusion_; }

 private:
  const GaussianDiffusion& diffusion_;
};

class DdimReverse : public ReverseProcess {
 public:
  DdimReverse(const GaussianDiffusion& d, double eta) : diffusion_(d), eta_(eta) {}
  torch::Tensor step(const torch::Tensor& x_t, const torch::Tensor& x0_hat, int64_t t,
                     NoiseSource& noise) const override {
    auto z = eta_ > 0 ? noise.randn(x_t.sizes()) : torch::zeros_like(x_t);
    return diffusion_.ddim_step(x_t, x0_hat, t, z, eta_);
  }
  const GaussianDiffusion& diffusion() const override { return diffusion_; }

 private:
  const GaussianDiffusion& diffusion_;
  double eta_;
};

}  // namespace pcmdm
