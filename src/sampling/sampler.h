#pragma once
// A way of turning a stream of N prompts into one motion (paper Sec. 4.4; the samplers are
// listed in samplers.def, docs/SAMPLERS.md compares them).
// Every sampler works for any N >= 1 and returns the whole canvas [sum L_i, D] of normalised
// features, segment i occupying frames [first_frame_i, first_frame_i + L_i).
#include <torch/torch.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sampling/reverse_process.h"
#include "sampling/sampler_info.h"
#include "sampling/x0_predictor.h"

namespace pcmdm {

struct SegmentPlan {
  torch::Tensor text_emb;  // [E], computed once per prompt
  int n_frames = 0;        // L_i
};
using Plan = std::vector<SegmentPlan>;  // one entry per segment, in order

class Sampler {
 public:
  explicit Sampler(SamplerOptions options) : options_(std::move(options)) {}
  virtual ~Sampler() = default;
  virtual torch::Tensor sample(X0Predictor& model, const ReverseProcess& reverse, const Plan& plan,
                               NoiseSource& noise) = 0;
  const SamplerOptions& options() const { return options_; }

 protected:
  void start_progress(int total_steps) { done_ = 0, total_ = total_steps; }
  void step_done() {
    if (options_.on_step) options_.on_step(++done_, total_);
  }
  SamplerOptions options_;

 private:
  int done_ = 0, total_ = 0;
};

// Shared helpers.
std::vector<int> first_frames(const std::vector<SegmentPlan>& segments);
// The last h frames of `frames` [T, D] as a past tensor [1, h, D] (zero rows in front if T < h).
torch::Tensor last_frames(const torch::Tensor& frames, int h);
// Pads [T_i, D] tensors to [B, T_max, D] with zeros and returns the frame mask [B, T_max].
std::pair<torch::Tensor, torch::Tensor> pad_batch(const std::vector<torch::Tensor>& rows);

}  // namespace pcmdm
