#include "sampling/guided_denoiser.h"

namespace pcmdm {

GuidedDenoiser::GuidedDenoiser(Denoiser network, const GaussianDiffusion& diffusion, double guidance_scale)
    : network_(std::move(network)), diffusion_(diffusion), guidance_scale_(guidance_scale) {
  network_->eval();
}

static torch::Tensor repeat_rows(const torch::Tensor& t) { return t.defined() ? torch::cat({t, t}, 0) : t; }

torch::Tensor GuidedDenoiser::predict_x0(const DenoiserInput& in, int64_t step) {
  torch::NoGradGuard no_grad;
  const int64_t batch = in.x_t.size(0);
  auto timesteps =
      torch::full({batch}, diffusion_.model_timestep(step), torch::dtype(torch::kLong).device(in.x_t.device()));
  ++network_calls_;
  if (guidance_scale_ == 1.0) {
    return network_->forward(in.x_t, timesteps, in.text_emb, in.past, in.has_past, in.frame_mask);
  }
  // Rows [0, B) see the prompt, rows [B, 2B) see no text (zeros, as in training's text dropout).
  auto text = torch::cat({in.text_emb, torch::zeros_like(in.text_emb)}, 0);
  auto x0 = network_->forward(repeat_rows(in.x_t), repeat_rows(timesteps), text, repeat_rows(in.past),
                              repeat_rows(in.has_past), repeat_rows(in.frame_mask));
  auto cond = x0.narrow(0, 0, batch);
  auto uncond = x0.narrow(0, batch, batch);
  return uncond + guidance_scale_ * (cond - uncond);  // Eq. 5
}

int GuidedDenoiser::past_frames() const { return network_->config().past_frames; }
int GuidedDenoiser::feature_dim() const { return network_->config().feature_dim; }
int GuidedDenoiser::text_dim() const { return network_->config().text_dim; }
torch::Device GuidedDenoiser::device() const { return network_->parameters().front().device(); }

}  // namespace pcmdm
