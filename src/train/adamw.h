#pragma once
// AdamW (Loshchilov and Hutter; the update of torch.optim.AdamW) over named parameters, with its
// state in the open so checkpoints can store it by name and a resumed run continues exactly:
//   p <- p (1 - lr wd)
//   m <- b1 m + (1 - b1) g,   v <- b2 v + (1 - b2) g^2,   k <- k + 1
//   p <- p - lr / (1 - b1^k) * m / (sqrt(v) / sqrt(1 - b2^k) + eps)
// A parameter without a gradient this step is left alone (its k does not advance), as in torch.
#include <torch/torch.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace pcmdm {

struct AdamWOptions {
  double lr = 1e-4;
  double beta1 = 0.9, beta2 = 0.999;
  double eps = 1e-8;
  double weight_decay = 0.0;
};

struct AdamWParamState {
  torch::Tensor exp_avg, exp_avg_sq;  // m, v (shaped as the parameter, on its device)
  int64_t step = 0;                   // k
};

class AdamW {
 public:
  using NamedParams = std::vector<std::pair<std::string, torch::Tensor>>;
  AdamW(NamedParams params, AdamWOptions options);

  void zero_grad();
  void step();

  const NamedParams& params() const { return params_; }
  std::vector<torch::Tensor> param_tensors() const;
  const AdamWOptions& options() const { return options_; }
  void set_lr(double lr) { options_.lr = lr; }  // warm-up and schedules (TrainOptions::lr_at)
  // Per parameter name; a parameter that has never had a gradient has no entry.
  std::map<std::string, AdamWParamState>& state() { return state_; }
  const std::map<std::string, AdamWParamState>& state() const { return state_; }

 private:
  NamedParams params_;
  AdamWOptions options_;
  std::map<std::string, AdamWParamState> state_;
};

}  // namespace pcmdm
