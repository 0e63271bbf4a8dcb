// The forward process q(x_t | x_0), the posterior q(x_{t-1} | x_t, x_0) and the DDIM step, all
// driven by an x0 prediction (the denoiser predicts clean motion, paper Eq. 7).
#include "diffusion/gaussian_diffusion.h"

#include <cmath>

#include "util/error.h"

namespace pcmdm {

namespace {

torch::Tensor to_device_float(const std::vector<double>& v, torch::Device device) {
  return torch::tensor(v, torch::kFloat64).to(torch::kFloat32).to(device);
}

// A per-row coefficient [B] reshaped to broadcast over x: [B, 1, 1, ...].
torch::Tensor per_row(const torch::Tensor& coef, const torch::Tensor& x) {
  std::vector<int64_t> shape(size_t(x.dim()), 1);
  shape[0] = coef.size(0);
  return coef.view(shape);
}

}  // namespace

GaussianDiffusion::GaussianDiffusion(Schedule schedule, torch::Device device)
    : schedule_(std::move(schedule)), device_(device) {
  std::vector<double> sqrt_ac, sqrt_one_minus_ac;
  for (double ac : schedule_.alphas_cumprod) {
    sqrt_ac.push_back(std::sqrt(ac));
    sqrt_one_minus_ac.push_back(std::sqrt(1.0 - ac));
  }
  sqrt_ac_ = to_device_float(sqrt_ac, device_);
  sqrt_one_minus_ac_ = to_device_float(sqrt_one_minus_ac, device_);
  timestep_map_ = torch::tensor(schedule_.timestep_map, torch::kInt64).to(device_);
}

GaussianDiffusion GaussianDiffusion::cosine(int num_timesteps, int sampling_steps, torch::Device device,
                                            bool ddim_spacing) {
  check_input(sampling_steps >= 1 && sampling_steps <= num_timesteps, "sampling steps",
              std::to_string(sampling_steps) + " is outside 1.." + std::to_string(num_timesteps));
  // As the authors' create_gaussian_diffusion: always a SpacedDiffusion, even over all T steps.
  const std::string spec = (ddim_spacing ? "ddim" : "") + std::to_string(sampling_steps);
  const std::vector<double> base = cosine_betas(num_timesteps);
  return GaussianDiffusion(respace(base, space_timesteps(num_timesteps, spec)), device);
}

void GaussianDiffusion::check_step(int64_t t) const {
  if (t < 0 || t >= num_timesteps())
    fail_internal("diffusion step " + std::to_string(t) + " outside 0.." + std::to_string(num_timesteps() - 1));
}

torch::Tensor GaussianDiffusion::model_timesteps(const torch::Tensor& t) const {
  return timestep_map_.index_select(0, t.to(device_, torch::kInt64));
}

// q(x_t | x_0) = N(sqrt(ac_t) x_0, (1 - ac_t) I): x_t = sqrt(ac_t) x_0 + sqrt(1 - ac_t) eps.
torch::Tensor GaussianDiffusion::q_sample(const torch::Tensor& x0, const torch::Tensor& t,
                                          const torch::Tensor& noise) const {
  const torch::Tensor idx = t.to(device_, torch::kInt64);
  const torch::Tensor a = per_row(sqrt_ac_.index_select(0, idx), x0).to(x0.dtype());
  const torch::Tensor b = per_row(sqrt_one_minus_ac_.index_select(0, idx), x0).to(x0.dtype());
  return a * x0 + b * noise;
}

// mu~_t(x_t, x_0) = coef1_t x_0 + coef2_t x_t (DDPM Eq. 7).
torch::Tensor GaussianDiffusion::posterior_mean(const torch::Tensor& x_t, const torch::Tensor& x0, int64_t t) const {
  check_step(t);
  return x0 * schedule_.posterior_mean_coef1[size_t(t)] + x_t * schedule_.posterior_mean_coef2[size_t(t)];
}

// x_{t-1} = mu~_t + exp(log(beta~_t) / 2) z, with z = 0 at t = 0 (fixed small variance).
torch::Tensor GaussianDiffusion::sample_posterior(const torch::Tensor& x_t, const torch::Tensor& x0, int64_t t,
                                                  const torch::Tensor& noise) const {
  const torch::Tensor mean = posterior_mean(x_t, x0, t);
  if (t == 0) return mean;
  const torch::Tensor z = noise.defined() ? noise : torch::randn_like(x_t);
  return mean + z * std::exp(0.5 * schedule_.posterior_log_variance_clipped[size_t(t)]);
}

// eps = (x_t / sqrt(ac_t) - x_0) / sqrt(1 / ac_t - 1), the inverse of q_sample.
torch::Tensor GaussianDiffusion::eps_from_x0(const torch::Tensor& x_t, const torch::Tensor& x0, int64_t t) const {
  check_step(t);
  const double ac = schedule_.alphas_cumprod[size_t(t)];
  return (x_t * std::sqrt(1.0 / ac) - x0) / std::sqrt(1.0 / ac - 1.0);
}

// DDIM (Song et al., Eq. 12): x_{t-1} = sqrt(ac_prev) x_0 + sqrt(1 - ac_prev - sigma^2) eps + sigma z,
// sigma = eta sqrt((1 - ac_prev) / (1 - ac_t)) sqrt(1 - ac_t / ac_prev).
torch::Tensor GaussianDiffusion::ddim_step(const torch::Tensor& x_t, const torch::Tensor& x0, int64_t t,
                                           const torch::Tensor& noise, double eta) const {
  check_step(t);
  const double ac = schedule_.alphas_cumprod[size_t(t)];
  const double ac_prev = schedule_.alphas_cumprod_prev[size_t(t)];
  const double sigma = eta * std::sqrt((1.0 - ac_prev) / (1.0 - ac)) * std::sqrt(1.0 - ac / ac_prev);
  const torch::Tensor eps = eps_from_x0(x_t, x0, t);
  torch::Tensor mean = x0 * std::sqrt(ac_prev) + eps * std::sqrt(std::max(0.0, 1.0 - ac_prev - sigma * sigma));
  if (t == 0 || sigma == 0.0) return mean;
  const torch::Tensor z = noise.defined() ? noise : torch::randn_like(x_t);
  return mean + z * sigma;
}

}  // namespace pcmdm
