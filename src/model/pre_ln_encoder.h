#pragma once
// A pre-LN transformer encoder (DenoiserConfig::pre_ln, docs/MODEL.md): every layer adds to a
// residual stream that nothing normalises, x <- x + Attn(LN1(x)), x <- x + FF(LN2(x)), and the
// stream is returned without a final norm. The frame tokens' W_in x_t then reach the output
// projection unchanged unless a layer learns to change them, so copying x_t at low noise is a
// single linear map (W_out W_in) instead of something every post-LN layer has to relearn through
// its norm. LibTorch's C++ TransformerEncoderLayer has no norm_first option, hence this module.
#include <torch/torch.h>

namespace pcmdm {

class PreLnEncoderLayerImpl : public torch::nn::Module {
 public:
  PreLnEncoderLayerImpl(int64_t d, int64_t heads, int64_t ff, double dropout);
  // x [S, B, d], ignore [B, S] bool (true = a padding key): [S, B, d]
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& ignore);

 private:
  torch::nn::LayerNorm norm1_{nullptr}, norm2_{nullptr};
  torch::nn::MultiheadAttention attention_{nullptr};
  torch::nn::Linear linear1_{nullptr}, linear2_{nullptr};
  torch::nn::Dropout dropout_{nullptr};
};
TORCH_MODULE(PreLnEncoderLayer);

class PreLnEncoderImpl : public torch::nn::Module {
 public:
  PreLnEncoderImpl(int64_t d, int64_t heads, int64_t ff, double dropout, int64_t layers);
  torch::Tensor forward(torch::Tensor x, const torch::Tensor& ignore);

 private:
  torch::nn::ModuleList layers_{nullptr};
};
TORCH_MODULE(PreLnEncoder);

}  // namespace pcmdm
