#pragma once
// The built-in text encoder: needs no download and trains jointly with the denoiser on the
// dataset's own texts. Words -> embeddings + sinusoidal positions -> a small transformer encoder
// (key-padding mask) -> mean over the words -> linear to dim().
//   e = W_out * mean_{i in words} Transformer(E[w_i] + PE(i))
// Training calls encode() (or tokenize() + forward()) in train mode and backpropagates through
// it; at inference wrap calls in torch::NoGradGuard and call eval().
#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "text/text_encoder.h"
#include "text/word_tokenizer.h"

namespace pcmdm {

struct BuiltinTextEncoderConfig {
  int word_dim = 128;  // word embedding and transformer width
  int num_layers = 2;
  int num_heads = 4;
  int ff_dim = 512;
  double dropout = 0.1;
  int dim = 256;  // output embedding size

  nlohmann::json to_json() const;
  // Missing fields keep their defaults; throws BadInput naming `where` on bad values.
  static BuiltinTextEncoderConfig from_json(const nlohmann::json& j, const std::string& where);
};

class BuiltinTextEncoderImpl : public torch::nn::Module, public TextEncoder {
 public:
  BuiltinTextEncoderImpl(const BuiltinTextEncoderConfig& config, WordTokenizer tokenizer);

  // token_ids [B, L] int64, mask [B, L] bool (true at words; at least one per row) -> [B, dim()].
  torch::Tensor forward(const torch::Tensor& token_ids, const torch::Tensor& mask);
  // Prompts -> padded ids and mask on this encoder's device (BadInput for unknown words etc.).
  WordTokenizer::Batch tokenize(const std::vector<std::string>& texts) const;

  torch::Tensor encode(const std::vector<std::string>& texts) override;
  int dim() const override { return config_.dim; }

  const BuiltinTextEncoderConfig& config() const { return config_; }
  const WordTokenizer& tokenizer() const { return tokenizer_; }
  // {"config": {...}, "vocabulary": {...}}: everything but the weights.
  nlohmann::json to_json() const;

 private:
  torch::Device device() const;

  BuiltinTextEncoderConfig config_;
  WordTokenizer tokenizer_;
  torch::nn::Embedding word_embedding_{nullptr};
  torch::Tensor positions_;  // [max_words, word_dim], fixed sinusoidal
  torch::nn::TransformerEncoder encoder_{nullptr};
  torch::nn::Linear out_proj_{nullptr};
};
TORCH_MODULE(BuiltinTextEncoder);

// A fresh (randomly initialised) encoder from BuiltinTextEncoderImpl::to_json() output.
BuiltinTextEncoder builtin_text_encoder_from_json(const nlohmann::json& j, const std::string& where);

// One .safetensors file: the weights, and to_json() in the metadata key "pcmdm.text_encoder".
void save_builtin_text_encoder(BuiltinTextEncoderImpl& encoder, const std::string& path);  // atomic
BuiltinTextEncoder load_builtin_text_encoder(const std::string& path);

}  // namespace pcmdm
