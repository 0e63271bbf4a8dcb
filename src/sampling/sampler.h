#pragma once
// The four ways of turning a stream of N prompts into one motion (paper Sec. 4.4, DESIGN.md 6).
// Every sampler works for any N >= 1 and returns the whole canvas [sum L_i, D] of normalised
// features, segment i occupying frames [first_frame_i, first_frame_i + L_i).
#include <torch/torch.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sampling/reverse_process.h"
#include "sampling/sampler_options.h"
#include "sampling/x0_predictor.h"

namespace pcmdm {

struct SegmentPlan {
  torch::Tensor text_emb;  // [E], computed once per prompt
  int n_frames = 0;        // L_i
};

class Sampler {
 public:
  explicit Sampler(SamplerOptions options) : options_(std::move(options)) {}
  virtual ~Sampler() = default;
  virtual torch::Tensor sample(X0Predictor& model, const ReverseProcess& reverse,
                               const std::vector<SegmentPlan>& segments, NoiseSource& noise) = 0;
  virtual std::string name() const = 0;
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

// One of sampler_names(); throws BadInput otherwise.
std::unique_ptr<Sampler> make_sampler(const std::string& name, const SamplerOptions& options);

// Validates a plan against a sampler's needs (lengths vs. transition/inpaint frames, N >= 1).
void check_plan(const std::string& sampler, const std::vector<SegmentPlan>& segments,
                const SamplerOptions& options, int max_frames);

// Shared helpers.
std::vector<int> first_frames(const std::vector<SegmentPlan>& segments);
// The last h frames of `frames` [T, D] as a past tensor [1, h, D] (zero rows in front if T < h).
torch::Tensor last_frames(const torch::Tensor& frames, int h);
// Pads [T_i, D] tensors to [B, T_max, D] with zeros and returns the frame mask [B, T_max].
std::pair<torch::Tensor, torch::Tensor> pad_batch(const std::vector<torch::Tensor>& rows);

}  // namespace pcmdm
