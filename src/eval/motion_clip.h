#pragma once
// The MotionCLIP evaluator (paper Sec. 5.2, Fig. 4; Table 5): a motion transformer and a text
// encoder mapped to one shared space, trained with a symmetric InfoNCE loss (temperature 0.1) on the
// training split. A pair is scored as its concatenated motion against "text_1, text_2".
//   motion: normalised features -> linear -> [CLS][frames] + sinusoidal positions -> transformer
//           (key-padding mask) -> CLS output -> linear -> unit vector
//   text:   BuiltinTextEncoder (its own vocabulary) -> unit vector
// Saved as a folder: evaluator.json (config, vocabulary, fps, provenance, test retrieval) and
// evaluator.safetensors (weights, the evaluator's own feature mean/std, a checksum).
#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "text/builtin_text_encoder.h"
#include "text/word_tokenizer.h"

namespace pcmdm {

struct MotionClipConfig {
  int feature_dim = 135;
  int latent_dim = 128;  // small CPU default; paper Table 5: 512 / 8 heads / FF 768 / 6 layers
  int num_heads = 4;
  int ff_dim = 256;
  int num_layers = 2;
  double dropout = 0.1;
  int embed_dim = 128;   // the shared space
  int max_frames = 200;  // longest motion (a pair of two segments) the positions cover
  double temperature = 0.1;
  BuiltinTextEncoderConfig text;  // text.dim is forced to embed_dim

  static MotionClipConfig small();    // the default above
  static MotionClipConfig paper();    // Table 5: 512, 8 heads, FF 768, 6 layers
  static MotionClipConfig authors();  // the authors' code: 256, 4 heads, FF 1024, 8 layers
  static MotionClipConfig preset(const std::string& name, const std::string& where);  // small|paper|authors

  nlohmann::json to_json() const;
  // Missing keys keep the defaults; BadInput naming `where` on bad values or unknown keys.
  static MotionClipConfig from_json(const nlohmann::json& j, const std::string& where);
};

class MotionEncoderImpl : public torch::nn::Module {
 public:
  explicit MotionEncoderImpl(const MotionClipConfig& config);
  // features [B, T, D] (normalised), frame_mask [B, T] bool (true = real frame) -> [B, embed_dim].
  torch::Tensor forward(const torch::Tensor& features, const torch::Tensor& frame_mask);

 private:
  torch::nn::Linear input_proj_{nullptr}, output_proj_{nullptr};
  torch::Tensor cls_token_, positions_;
  torch::nn::TransformerEncoder encoder_{nullptr};
};
TORCH_MODULE(MotionEncoder);

class MotionClipImpl : public torch::nn::Module {
 public:
  MotionClipImpl(const MotionClipConfig& config, WordTokenizer tokenizer);

  torch::Tensor encode_motion(const torch::Tensor& features, const torch::Tensor& frame_mask);  // unit rows
  torch::Tensor encode_text(const std::vector<std::string>& texts);                             // unit rows
  // Symmetric InfoNCE on cosine similarities / temperature. Rows with the same `keys` entry are
  // all positives of each other (a batch may hold the same instruction twice).
  torch::Tensor contrastive_loss(const torch::Tensor& motion_emb, const torch::Tensor& text_emb,
                                 const std::vector<std::string>& keys) const;

  const MotionClipConfig& config() const { return config_; }
  BuiltinTextEncoderImpl& text_encoder() { return *text_encoder_; }
  const BuiltinTextEncoderImpl& text_encoder() const { return *text_encoder_; }
  torch::Device device() const;

 private:
  MotionClipConfig config_;
  MotionEncoder motion_encoder_{nullptr};
  BuiltinTextEncoder text_encoder_{nullptr};
};
TORCH_MODULE(MotionClip);

// The evaluator folder in memory: network, normalisation, and what it was trained on.
struct MotionClipEvaluator {
  MotionClip net{nullptr};
  std::vector<float> mean, std;  // its own feature normalisation (train split)
  double fps = 30.0;
  std::string dataset;            // name of the data it was trained on
  nlohmann::json provenance;      // steps, final loss, seed, ...
  nlohmann::json test_retrieval;  // R-precision on the test split, filled at the end of training

  static MotionClipEvaluator load(const std::string& dir, torch::Device device);
  void save(const std::string& dir) const;  // atomic per file, weights first

  // Unnormalised features of motions (each n_frames x dim floats, row-major) -> [N, embed_dim]
  // on the CPU, in eval mode without gradients, in batches.
  torch::Tensor embed_motions(const std::vector<std::vector<float>>& features, int batch = 64);
  torch::Tensor embed_texts(const std::vector<std::string>& texts, int batch = 256);
  int feature_dim() const { return net->config().feature_dim; }
};

// Pads [T_i, D] float rows (normalised already) into [B, T_max, D] and the frame mask [B, T_max].
std::pair<torch::Tensor, torch::Tensor> pad_motions(const std::vector<torch::Tensor>& rows);

}  // namespace pcmdm
