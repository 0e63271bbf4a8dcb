#pragma once
// The MDM baseline: every segment on its own, all in one batch. Transitions jump.
#include "sampling/sampler.h"

namespace pcmdm {

class IndependentSampler : public Sampler {
 public:
  using Sampler::Sampler;
  torch::Tensor sample(X0Predictor& model, const ReverseProcess& reverse,
                       const std::vector<SegmentPlan>& segments, NoiseSource& noise) override;
  std::string name() const override { return info().name; }
  static SamplerInfo info();
};

}  // namespace pcmdm
