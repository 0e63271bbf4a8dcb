#pragma once
// Predictors with a closed form, so the samplers' bookkeeping can be checked exactly.
#include "sampling/x0_predictor.h"

namespace pcmdm::testing {

// x̂_0 = 0.5 x_t + c, where c is the first entry of the row's text embedding (one value per
// prompt) plus, when the row has a past, the mean of its past frames. Padding frames give 1000.
class AffinePredictor : public X0Predictor {
 public:
  AffinePredictor(int dim, int past_frames) : dim_(dim), past_(past_frames) {}
  torch::Tensor predict_x0(const DenoiserInput& in, int64_t) override {
    ++network_calls_;
    last_batch_rows = in.x_t.size(0);
    auto c = in.text_emb.select(1, 0).view({-1, 1, 1});
    if (in.past.defined()) {
      auto past_mean = in.past.mean({1, 2}).view({-1, 1, 1});
      auto has = in.has_past.defined() ? in.has_past.to(torch::kFloat32).view({-1, 1, 1}) : torch::ones_like(past_mean);
      c = c + has * past_mean;
    }
    auto x0 = 0.5 * in.x_t + c;
    if (in.frame_mask.defined()) x0 = torch::where(in.frame_mask.unsqueeze(2), x0, torch::full_like(x0, 1000.0));
    return x0;
  }
  int past_frames() const override { return past_; }
  int feature_dim() const override { return dim_; }
  int text_dim() const override { return 4; }
  torch::Device device() const override { return torch::kCPU; }
  int64_t last_batch_rows = 0;

 private:
  int dim_, past_;
};

}  // namespace pcmdm::testing
