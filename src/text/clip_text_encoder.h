#pragma once
// CLIP as the paper uses it: a frozen text tower; a prompt's embedding is the raw projected EOT
// feature (512-d for ViT-B/32), not L2-normalised, as MDM's encode_text returns it.
#include <torch/torch.h>

#include <memory>
#include <string>

#include "text/clip_text_model.h"
#include "text/clip_tokenizer.h"
#include "text/text_encoder.h"

namespace pcmdm {

class ClipTextEncoder : public TextEncoder {
 public:
  // Freezes the model (eval mode, no gradients). Throws BadInput when the tokenizer's ids do not
  // fit the model's token embedding.
  ClipTextEncoder(ClipTokenizer tokenizer, ClipTextModel model);

  // `weights`: a .safetensors file, or a directory holding model.safetensors (a Hugging Face
  // snapshot of openai/clip-vit-base-patch32). `tokenizer`: see ClipTokenizer::load; "" means the
  // weights' directory.
  static std::unique_ptr<ClipTextEncoder> load(const std::string& weights, const std::string& tokenizer = "",
                                               torch::Device device = torch::kCPU);

  // [B, projection_dim] on the model's device. Throws BadInput for an empty prompt.
  torch::Tensor encode(const std::vector<std::string>& texts) override;
  int dim() const override { return int(model_->config().projection_dim); }

  const ClipTokenizer& tokenizer() const { return tokenizer_; }
  ClipTextModel model() const { return model_; }

 private:
  ClipTokenizer tokenizer_;
  ClipTextModel model_;
};

}  // namespace pcmdm
