#include "model/pre_ln_encoder.h"

namespace pcmdm {

namespace nn = torch::nn;

PreLnEncoderLayerImpl::PreLnEncoderLayerImpl(int64_t d, int64_t heads, int64_t ff, double dropout) {
  norm1_ = register_module("norm1", nn::LayerNorm(nn::LayerNormOptions({d})));
  norm2_ = register_module("norm2", nn::LayerNorm(nn::LayerNormOptions({d})));
  attention_ =
      register_module("self_attn", nn::MultiheadAttention(nn::MultiheadAttentionOptions(d, heads).dropout(dropout)));
  linear1_ = register_module("linear1", nn::Linear(d, ff));
  linear2_ = register_module("linear2", nn::Linear(ff, d));
  dropout_ = register_module("dropout", nn::Dropout(dropout));
}

torch::Tensor PreLnEncoderLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& ignore) {
  const torch::Tensor h = norm1_->forward(x);
  const torch::Tensor attended = std::get<0>(attention_->forward(h, h, h, ignore, /*need_weights=*/false));
  const torch::Tensor y = x + dropout_->forward(attended);
  const torch::Tensor hidden = dropout_->forward(torch::gelu(linear1_->forward(norm2_->forward(y))));
  return y + dropout_->forward(linear2_->forward(hidden));
}

PreLnEncoderImpl::PreLnEncoderImpl(int64_t d, int64_t heads, int64_t ff, double dropout, int64_t layers) {
  layers_ = register_module("layers", nn::ModuleList());
  for (int64_t i = 0; i < layers; ++i) layers_->push_back(PreLnEncoderLayer(d, heads, ff, dropout));
}

torch::Tensor PreLnEncoderImpl::forward(torch::Tensor x, const torch::Tensor& ignore) {
  for (const auto& layer : *layers_) x = layer->as<PreLnEncoderLayer>()->forward(x, ignore);
  return x;
}

}  // namespace pcmdm
