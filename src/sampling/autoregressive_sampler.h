#pragma once
// PCMDM's autoregressive generation: segment i is sampled conditioned on the last h frames of
// segment i-1 (the past encoder's X^h). With an MDM network it is the independent sampler, in turn.
#include "sampling/sampler.h"

namespace pcmdm {

class AutoregressiveSampler : public Sampler {
 public:
  using Sampler::Sampler;
  torch::Tensor sample(X0Predictor& model, const ReverseProcess& reverse,
                       const std::vector<SegmentPlan>& segments, NoiseSource& noise) override;
  std::string name() const override { return info().name; }
  static SamplerInfo info();
};

}  // namespace pcmdm
