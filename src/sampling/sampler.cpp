#include "sampling/sampler.h"

namespace pcmdm {

std::vector<int> first_frames(const std::vector<SegmentPlan>& segments) {
  std::vector<int> firsts;
  int at = 0;
  for (const auto& s : segments) {
    firsts.push_back(at);
    at += s.n_frames;
  }
  return firsts;
}

torch::Tensor last_frames(const torch::Tensor& frames, int h) {
  const int64_t n = frames.size(0);
  if (n >= h) return frames.narrow(0, n - h, h).unsqueeze(0);
  auto pad = torch::zeros({h - n, frames.size(1)}, frames.options());
  return torch::cat({pad, frames}, 0).unsqueeze(0);
}

std::pair<torch::Tensor, torch::Tensor> pad_batch(const std::vector<torch::Tensor>& rows) {
  int64_t longest = 0;
  for (const auto& r : rows) longest = std::max(longest, r.size(0));
  const int64_t batch = int64_t(rows.size()), dim = rows.front().size(1);
  auto out = torch::zeros({batch, longest, dim}, rows.front().options());
  auto mask = torch::zeros({batch, longest}, torch::dtype(torch::kBool).device(out.device()));
  for (int64_t b = 0; b < batch; ++b) {
    out[b].narrow(0, 0, rows[b].size(0)).copy_(rows[b]);
    mask[b].narrow(0, 0, rows[b].size(0)).fill_(true);
  }
  return {out, mask};
}

}  // namespace pcmdm
