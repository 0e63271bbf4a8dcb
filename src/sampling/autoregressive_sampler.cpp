// PCMDM's autoregressive generation: segment i is sampled conditioned on the last h frames of
// segment i-1 (the past encoder's X^h). With an MDM network it is the independent sampler, in turn.
#include "sampling/denoise_loop.h"
#include "sampling/sampler.h"
#include "sampling/sampler_registry.h"

namespace pcmdm {

class AutoregressiveSampler : public Sampler {
 public:
  using Sampler::Sampler;
  torch::Tensor sample(X0Predictor& model, const ReverseProcess& reverse, const Plan& plan,
                       NoiseSource& noise) override;
};

torch::Tensor AutoregressiveSampler::sample(X0Predictor& model, const ReverseProcess& reverse,
                                            const std::vector<SegmentPlan>& segments, NoiseSource& noise) {
  start_progress(reverse.num_steps() * int(segments.size()));
  std::vector<torch::Tensor> generated;
  for (const auto& segment : segments) {
    torch::Tensor past;  // X^h: the last h frames of the previous segment
    if (!generated.empty() && model.past_frames() > 0) past = last_frames(generated.back(), model.past_frames());
    auto x_T = noise.randn({1, segment.n_frames, model.feature_dim()});
    auto input = segment_input(model, x_T, segment.text_emb, past);
    generated.push_back(denoise(model, reverse, input, noise, nullptr, [&] { step_done(); })[0]);
  }
  return torch::cat(generated, 0);
}

static SamplerInfo autoregressive_sampler_info() {
  return {/*name*/ "autoregressive",
          /*summary*/ "PCMDM: each segment conditioned on the last h frames of the one before", /*streams*/ true,
          /*why_not_streams*/ "", TableRow::PcmdmBase};
}

SamplerEntry autoregressive_sampler_entry() { return entry_of<AutoregressiveSampler>(autoregressive_sampler_info()); }

}  // namespace pcmdm
