#include "train/adamw.h"

#include <cmath>

namespace pcmdm {

AdamW::AdamW(NamedParams params, AdamWOptions options) : params_(std::move(params)), options_(options) {}

void AdamW::zero_grad() {
  for (auto& [name, p] : params_)
    if (p.grad().defined()) p.mutable_grad() = torch::Tensor();  // set_to_none, as torch 2.x
}

std::vector<torch::Tensor> AdamW::param_tensors() const {
  std::vector<torch::Tensor> out;
  for (const auto& [name, p] : params_) out.push_back(p);
  return out;
}

void AdamW::step() {
  torch::NoGradGuard no_grad;
  const AdamWOptions& o = options_;
  for (auto& [name, p] : params_) {
    const torch::Tensor& g = p.grad();
    if (!g.defined()) continue;
    AdamWParamState& s = state_[name];
    if (s.step == 0) {
      s.exp_avg = torch::zeros_like(p, torch::MemoryFormat::Preserve);
      s.exp_avg_sq = torch::zeros_like(p, torch::MemoryFormat::Preserve);
    }
    s.step += 1;
    if (o.weight_decay != 0) p.mul_(1.0 - o.lr * o.weight_decay);  // decoupled decay
    s.exp_avg.mul_(o.beta1).add_(g, 1.0 - o.beta1);
    s.exp_avg_sq.mul_(o.beta2).addcmul_(g, g, 1.0 - o.beta2);
    const double bias1 = 1.0 - std::pow(o.beta1, double(s.step));
    const double bias2 = 1.0 - std::pow(o.beta2, double(s.step));
    const torch::Tensor denom = (s.exp_avg_sq.sqrt() / std::sqrt(bias2)).add_(o.eps);
    p.addcdiv_(s.exp_avg, denom, -o.lr / bias1);
  }
}

}  // namespace pcmdm
