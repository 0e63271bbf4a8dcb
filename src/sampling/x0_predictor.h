#pragma once
// What every sampler talks to: something that predicts the clean motion x̂_0 from x_t.
// GuidedDenoiser (classifier-free guidance over the trained network) is the real one; tests can
// plug in closed-form predictors to check the samplers' bookkeeping exactly.
#include <torch/torch.h>

#include <cstdint>

namespace pcmdm {

struct DenoiserInput {
  torch::Tensor x_t;         // [B, T, D]
  torch::Tensor text_emb;    // [B, E]
  torch::Tensor past;        // [B, h, D], or undefined when the model has no past encoder
  torch::Tensor has_past;    // [B] bool, or undefined (all true when past is given)
  torch::Tensor frame_mask;  // [B, T] bool (true = real frame), or undefined (all real)
};

class X0Predictor {
 public:
  virtual ~X0Predictor() = default;
  // x̂_0 = Y_θ(x_t, t, P, X^h) for step index `step` of the sampling schedule; [B, T, D].
  virtual torch::Tensor predict_x0(const DenoiserInput& in, int64_t step) = 0;
  virtual int past_frames() const = 0;  // h (0 for MDM)
  virtual int feature_dim() const = 0;
  virtual int text_dim() const = 0;
  virtual torch::Device device() const = 0;
  int64_t network_calls() const { return network_calls_; }

 protected:
  int64_t network_calls_ = 0;
};

}  // namespace pcmdm
