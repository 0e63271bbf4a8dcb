#include "model/correction_net.h"

namespace pcmdm {

CorrectionNetImpl::CorrectionNetImpl(int64_t features, int64_t hidden, int64_t kernel_frames, int64_t condition_dim) {
  namespace nn = torch::nn;
  const auto conv = [](int64_t in, int64_t out, int64_t k) {
    return nn::Conv1d(nn::Conv1dOptions(in, out, k).padding(k / 2));
  };
  linear_ = register_module("linear", conv(2 * features, features, kernel_frames));
  conv_in_ = register_module("conv_in", conv(2 * features, hidden, kernel_frames));
  film_ = register_module("film", nn::Linear(condition_dim, 2 * hidden));
  conv_mid_ = register_module("conv_mid", conv(hidden, hidden, kernel_frames));
  conv_out_ = register_module("conv_out", conv(hidden, features, 1));
  torch::NoGradGuard no_grad;  // zero: no correction at the start; the scale starts at 1, the shift at 0
  linear_->weight.zero_();
  linear_->bias.zero_();
  film_->weight.zero_();
  film_->bias.zero_();
  conv_out_->weight.zero_();
  conv_out_->bias.zero_();
}

torch::Tensor CorrectionNetImpl::forward(const torch::Tensor& u, const torch::Tensor& f, const torch::Tensor& condition,
                                         const torch::Tensor& real) {
  const torch::Tensor keep = real.to(u.scalar_type()).unsqueeze(1);        // [B, 1, T]
  const torch::Tensor in = torch::cat({u, f}, -1).transpose(1, 2) * keep;  // [B, 2D, T]
  const auto film = film_->forward(condition).unsqueeze(-1).chunk(2, 1);   // [B, H, 1] each
  torch::Tensor h = torch::gelu(conv_in_->forward(in) * (1.0 + film[0]) + film[1]) * keep;
  h = torch::gelu(conv_mid_->forward(h)) * keep;
  return (linear_->forward(in) + conv_out_->forward(h)).transpose(1, 2);
}

}  // namespace pcmdm
