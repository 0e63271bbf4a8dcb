#include "sampling/inpainting_sampler.h"

#include "sampling/denoise_loop.h"
#include "sampling/sampler_registry.h"
#include "util/error.h"

namespace pcmdm {

void overwrite_known_frames(torch::Tensor& x0_hat, const torch::Tensor& known_frames) {
  x0_hat.narrow(1, 0, known_frames.size(1)).copy_(known_frames);  // Eq. 8b
}

torch::Tensor InpaintingSampler::sample(X0Predictor& model, const ReverseProcess& reverse,
                                        const std::vector<SegmentPlan>& segments, NoiseSource& noise) {
  start_progress(reverse.num_steps() * int(segments.size()));
  const int k = options_.inpaint_frames, h = model.past_frames();
  std::vector<torch::Tensor> generated;
  inpainted_prefixes_.clear();
  for (const auto& segment : segments) {
    if (generated.empty()) {  // the first segment has nothing to inpaint from
      auto input = segment_input(model, noise.randn({1, segment.n_frames, model.feature_dim()}), segment.text_emb, {});
      generated.push_back(denoise(model, reverse, input, noise, nullptr, [&] { step_done(); })[0]);
      continue;
    }
    const torch::Tensor& previous = generated.back();
    auto known_frames = last_frames(previous, k);  // X^ref's known part, [1, k, D]
    torch::Tensor past = h > 0 ? last_frames(previous, h) : torch::Tensor();
    auto x_T = noise.randn({1, k + segment.n_frames, model.feature_dim()});  // Y_T, length k + L
    auto input = segment_input(model, x_T, segment.text_emb, past);
    auto edit = [&](torch::Tensor& x0_hat) { overwrite_known_frames(x0_hat, known_frames); };
    auto y0 = denoise(model, reverse, input, noise, edit, [&] { step_done(); })[0];
    inpainted_prefixes_.push_back(y0.narrow(0, 0, k));
    generated.push_back(y0.narrow(0, k, segment.n_frames));  // drop the k inpainted frames
  }
  return torch::cat(generated, 0);
}

static SamplerInfo inpainting_sampler_info() {
  SamplerInfo i;
  i.name = "inpainting";
  i.summary = "Past Inpainting Sampling (Eq. 8): each segment starts from the last k frames of the one before";
  i.streams = true;
  i.check_options = [](const SamplerOptions& o) {
    check_input(o.inpaint_frames >= 1, "--inpaint-frames", "must be at least 1");
  };
  // Segment i > 0 is denoised k frames longer; every segment but the last lends its last k.
  i.window_frames = [](size_t index, const std::vector<int>& lengths, const SamplerOptions& o) {
    const int n = lengths[index], k = o.inpaint_frames;
    check_input(index + 1 == lengths.size() || n >= k, "prompt " + std::to_string(index + 1),
                std::to_string(n) + " frames is shorter than the " + std::to_string(k) + " inpainting frames");
    return index > 0 ? n + k : n;
  };
  return i;
}

SamplerEntry inpainting_sampler_entry() { return entry_of<InpaintingSampler>(inpainting_sampler_info()); }

}  // namespace pcmdm
