#include "sampling/sampler.h"

#include "sampling/autoregressive_sampler.h"
#include "sampling/compositional_sampler.h"
#include "sampling/independent_sampler.h"
#include "sampling/inpainting_sampler.h"
#include "util/error.h"

namespace pcmdm {

std::unique_ptr<Sampler> make_sampler(const std::string& name, const SamplerOptions& options) {
  if (name == "independent") return std::make_unique<IndependentSampler>(options);
  if (name == "autoregressive") return std::make_unique<AutoregressiveSampler>(options);
  if (name == "inpainting") return std::make_unique<InpaintingSampler>(options);
  if (name == "compositional") return std::make_unique<CompositionalSampler>(options);
  fail_input("--sampler", "unknown sampler '" + name +
                              "' (expected independent, autoregressive, inpainting or compositional)");
}

void check_plan(const std::string& sampler, const std::vector<SegmentPlan>& segments,
                const SamplerOptions& options, int max_frames) {
  check_input(!segments.empty(), "prompts", "at least one prompt is needed");
  for (size_t i = 0; i < segments.size(); ++i) {
    const int n = segments[i].n_frames;
    const std::string where = "prompt " + std::to_string(i + 1);
    check_input(n >= 1, where, "length must be at least one frame");
    int longest = n;
    if (sampler == "compositional") {
      check_input(options.transition_frames >= 0 && options.transition_frames % 2 == 0,
                  "--transition-frames", "must be an even number >= 0");
      check_input(segments.size() == 1 || n > options.transition_frames, where,
                  std::to_string(n) + " frames is not longer than the " +
                      std::to_string(options.transition_frames) + " transition frames");
      longest = n + options.transition_frames;
    }
    if (sampler == "inpainting") {
      check_input(options.inpaint_frames >= 1, "--inpaint-frames", "must be at least 1");
      if (i > 0) longest = n + options.inpaint_frames;
      check_input(i + 1 == segments.size() || n >= options.inpaint_frames, where,
                  std::to_string(n) + " frames is shorter than the " +
                      std::to_string(options.inpaint_frames) + " inpainting frames");
    }
    check_input(longest <= max_frames, where,
                std::to_string(n) + " frames is longer than the model supports (" +
                    std::to_string(max_frames) + " frames including sampler margins)");
  }
}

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
