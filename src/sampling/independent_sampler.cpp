// The MDM baseline: every segment on its own, all in one batch. Transitions jump.
#include "sampling/denoise_loop.h"
#include "sampling/sampler.h"
#include "sampling/sampler_registry.h"

namespace pcmdm {

class IndependentSampler : public Sampler {
 public:
  using Sampler::Sampler;
  torch::Tensor sample(X0Predictor& model, const ReverseProcess& reverse, const Plan& plan,
                       NoiseSource& noise) override;
};

torch::Tensor IndependentSampler::sample(X0Predictor& model, const ReverseProcess& reverse,
                                         const std::vector<SegmentPlan>& segments, NoiseSource& noise) {
  start_progress(reverse.num_steps());
  const int64_t n = int64_t(segments.size()), dim = model.feature_dim();
  std::vector<torch::Tensor> noise_rows, texts;
  for (const auto& s : segments) {
    noise_rows.push_back(noise.randn({s.n_frames, dim}));
    texts.push_back(s.text_emb);
  }
  auto [x_T, mask] = pad_batch(noise_rows);
  DenoiserInput input{x_T, torch::stack(texts), {}, {}, mask};
  if (model.past_frames() > 0) {  // a PCMDM network sampled without its past
    input.past = torch::zeros({n, model.past_frames(), dim}, x_T.options());
    input.has_past = torch::zeros({n}, torch::dtype(torch::kBool).device(x_T.device()));
  }
  auto x0 = denoise(model, reverse, input, noise, nullptr, [&] { step_done(); });
  std::vector<torch::Tensor> parts;
  for (int64_t i = 0; i < n; ++i) parts.push_back(x0[i].narrow(0, 0, segments[i].n_frames));
  return torch::cat(parts, 0);
}

static SamplerInfo independent_sampler_info() {
  return {/*name*/ "independent",
          /*summary*/ "MDM's baseline: every segment on its own, in one batch (transitions jump)", /*streams*/ true,
          /*why_not_streams*/ "", TableRow::MdmBase};
}

SamplerEntry independent_sampler_entry() { return entry_of<IndependentSampler>(independent_sampler_info()); }

}  // namespace pcmdm
