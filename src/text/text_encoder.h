#pragma once
// Text encoders map prompts to one embedding each. Embeddings are computed once per prompt and
// reused at every diffusion step.
#include <torch/torch.h>

#include <string>
#include <vector>

namespace pcmdm {

class TextEncoder {
 public:
  virtual ~TextEncoder() = default;
  // [B, dim()] on the encoder's device. Throws BadInput for an empty prompt or, for encoders with
  // a closed vocabulary, for unknown words (naming them).
  virtual torch::Tensor encode(const std::vector<std::string>& texts) = 0;
  virtual int dim() const = 0;
};

}  // namespace pcmdm
