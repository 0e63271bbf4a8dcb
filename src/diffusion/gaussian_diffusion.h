#pragma once
// Gaussian diffusion with x0-prediction (DDPM, Ho et al.; improved-DDPM respacing; DDIM).
// The schedule is computed in double precision in plain C++ and matches the authors' code
// (testvectors/schedule_cosine_T1000.npy); tensors are made from it once per device.
#include <torch/torch.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcmdm {

struct Schedule {
  std::vector<double> betas, alphas_cumprod, alphas_cumprod_prev, posterior_variance, posterior_log_variance_clipped,
      posterior_mean_coef1, posterior_mean_coef2;
  std::vector<int64_t> timestep_map;  // step index -> timestep of the original T-step process
  int num_timesteps() const { return static_cast<int>(betas.size()); }
};

// betas_for_alpha_bar with alpha_bar(t) = cos((t + 0.008) / 1.008 * pi / 2)^2, max_beta 0.999.
std::vector<double> cosine_betas(int num_timesteps);
Schedule make_schedule(const std::vector<double>& betas);
// improved-DDPM space_timesteps: "50" (even strides per section), "ddim50" (stride T/50).
std::vector<int64_t> space_timesteps(int num_timesteps, const std::string& spec);
// A schedule on a subset of timesteps: betas = 1 - ac[i]/ac[prev] (SpacedDiffusion).
Schedule respace(const std::vector<double>& base_betas, const std::vector<int64_t>& use_timesteps);

class GaussianDiffusion {
 public:
  GaussianDiffusion(Schedule schedule, torch::Device device);
  static GaussianDiffusion cosine(int num_timesteps, int sampling_steps, torch::Device device,
                                  bool ddim_spacing = false);

  int num_timesteps() const { return schedule_.num_timesteps(); }
  const Schedule& schedule() const { return schedule_; }
  // The timestep the network sees for step index i (the original timestep, as in the authors'
  // code with rescale_timesteps=False).
  int64_t model_timestep(int64_t i) const { return schedule_.timestep_map.at(size_t(i)); }
  // The same for a tensor of step indices [B] (any device); returns [B] int64 on the device.
  torch::Tensor model_timesteps(const torch::Tensor& t) const;
  torch::Device device() const { return device_; }

  // q(x_t | x_0) = N(sqrt(ac_t) x_0, (1 - ac_t) I); t: [B] int64 step indices.
  torch::Tensor q_sample(const torch::Tensor& x0, const torch::Tensor& t, const torch::Tensor& noise) const;
  // mu~_t(x_t, x0) = coef1 x0 + coef2 x_t.
  torch::Tensor posterior_mean(const torch::Tensor& x_t, const torch::Tensor& x0, int64_t t) const;
  // One ancestral step: x_{t-1} ~ N(mu~_t(x_t, x0), beta~_t I), no noise at t = 0 (fixed small).
  // noise: a standard normal draw shaped as x_t, or undefined to draw one (torch's generator).
  torch::Tensor sample_posterior(const torch::Tensor& x_t, const torch::Tensor& x0, int64_t t,
                                 const torch::Tensor& noise) const;
  // One DDIM step (eta = 0 deterministic); noise as in sample_posterior, unused when eta = 0.
  torch::Tensor ddim_step(const torch::Tensor& x_t, const torch::Tensor& x0, int64_t t, const torch::Tensor& noise,
                          double eta = 0.0) const;
  torch::Tensor eps_from_x0(const torch::Tensor& x_t, const torch::Tensor& x0, int64_t t) const;

 private:
  void check_step(int64_t t) const;  // Internal error unless 0 <= t < num_timesteps()

  Schedule schedule_;
  torch::Device device_;
  torch::Tensor sqrt_ac_, sqrt_one_minus_ac_;  // [T] on device_, float32
  torch::Tensor timestep_map_;                 // [T] on device_, int64
};

}  // namespace pcmdm
