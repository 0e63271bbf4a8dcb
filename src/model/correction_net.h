#pragma once
// A small convolutional denoiser of x_t's residual beside the transformer (docs/MODEL.md,
// DenoiserConfig::correction_net_width): the x0 network's F says what the conditions predict, the
// residual r = x_t - sqrt(abar_t) F what x_t still holds, and this net learns, over a few frames and
// across all features at once, which part of r is motion. A linear convolution over frames (a
// space-time Wiener filter) plus two convolutions with GELU, the condition token z_t (noise level and text) as a scale
// and shift on their hidden channels; the linear path and the output convolution are zero at the start, so a trained x0
// network carries over unchanged.
#include <torch/torch.h>

namespace pcmdm {

class CorrectionNetImpl : public torch::nn::Module {
 public:
  // features D, hidden channels, kernel frames (odd), condition size d.
  CorrectionNetImpl(int64_t features, int64_t hidden, int64_t kernel_frames, int64_t condition_dim);

  // u, f [B, T, D] (the scaled residual and F), condition [B, d], real [B, T] bool: N(u, F, z_t)
  // [B, T, D]. Padding frames are zero in every layer, so a clip's output is what it would be alone.
  torch::Tensor forward(const torch::Tensor& u, const torch::Tensor& f, const torch::Tensor& condition,
                        const torch::Tensor& real);

 private:
  torch::nn::Conv1d linear_{nullptr}, conv_in_{nullptr}, conv_mid_{nullptr}, conv_out_{nullptr};
  torch::nn::Linear film_{nullptr};
};
TORCH_MODULE(CorrectionNet);

}  // namespace pcmdm
