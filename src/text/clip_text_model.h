#pragma once
// The CLIP ViT-B/32 text tower (Radford et al. 2021) with Hugging Face parameter names, so that
// `openai/clip-vit-base-patch32` safetensors load directly:
//   x = token_embedding[ids] + position_embedding
//   x = x + Attn(LN1(x))  (causal mask)      } num_layers pre-LN residual blocks
//   x = x + MLP(LN2(x))   (quick_gelu)       }
//   e = text_projection * LN_final(x)[EOT]   (EOT = position of the largest id, <|endoftext|>)
// Sizes are read from the weights, so smaller towers with the same layout load too.
#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/safetensors.h"

namespace pcmdm {

struct ClipTextConfig {
  int64_t vocab_size = 49408;
  int64_t context_length = 77;
  int64_t width = 512;
  int64_t num_layers = 12;
  int64_t num_heads = 8;
  int64_t mlp_dim = 2048;
  int64_t projection_dim = 512;
  double layer_norm_eps = 1e-5;
  bool quick_gelu = true;  // hidden_act "quick_gelu" x * sigmoid(1.702 x); false: exact "gelu"
};

// One pre-LN residual attention block ("text_model.encoder.layers.{i}.*").
class ClipEncoderLayerImpl : public torch::nn::Module {
 public:
  explicit ClipEncoderLayerImpl(const ClipTextConfig& config);
  // x [B, L, width]; causal_mask [L, L] additive (0 on and below the diagonal, -inf above).
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& causal_mask);

 private:
  torch::Tensor attention(const torch::Tensor& x, const torch::Tensor& causal_mask);
  torch::Tensor mlp(const torch::Tensor& x);

  int64_t num_heads_;
  bool quick_gelu_;
  torch::nn::Linear q_proj_{nullptr}, k_proj_{nullptr}, v_proj_{nullptr}, out_proj_{nullptr};
  torch::nn::Linear fc1_{nullptr}, fc2_{nullptr};
  torch::nn::LayerNorm layer_norm1_{nullptr}, layer_norm2_{nullptr};
};
TORCH_MODULE(ClipEncoderLayer);

class ClipTextModelImpl : public torch::nn::Module {
 public:
  explicit ClipTextModelImpl(const ClipTextConfig& config);

  // ids [B, L] int64 (L <= context_length) -> final-LayerNorm features [B, L, width].
  torch::Tensor hidden_states(const torch::Tensor& ids);
  // ids [B, L] -> text embeddings [B, projection_dim], taken at each row's largest id (EOT).
  torch::Tensor forward(const torch::Tensor& ids);

  const ClipTextConfig& config() const { return config_; }

 private:
  ClipTextConfig config_;
  torch::nn::Embedding token_embedding_{nullptr}, position_embedding_{nullptr};
  std::vector<ClipEncoderLayer> layers_;
  torch::nn::LayerNorm final_layer_norm_{nullptr};
  torch::nn::Linear text_projection_{nullptr};
};
TORCH_MODULE(ClipTextModel);

// Sizes from the tensors of `weights`; heads, LayerNorm eps and activation from `hf_config`
// (a Hugging Face config.json: CLIPConfig with "text_config", or CLIPTextConfig) when it is an
// object, else heads = width / 64 as in CLIP. Throws BadInput naming `where`.
ClipTextConfig clip_text_config_from_weights(const SafeTensorsFile& weights, const std::string& where,
                                             const nlohmann::json& hf_config = nullptr);

// Loads text_model.* and text_projection.weight of a safetensors file (vision weights are skipped).
// Reads config.json beside the file when present; num_heads > 0 overrides it.
ClipTextModel load_clip_text_model(const std::string& safetensors_path, int64_t num_heads = 0);

}  // namespace pcmdm
