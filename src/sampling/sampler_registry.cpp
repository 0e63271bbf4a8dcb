#include "sampling/sampler_registry.h"

namespace pcmdm {

#define PCMDM_SAMPLER(name) SamplerEntry name##_sampler_entry();
#include "sampling/samplers.def"
#undef PCMDM_SAMPLER

const std::vector<SamplerEntry>& sampler_registry() {
  static const std::vector<SamplerEntry> entries = {
#define PCMDM_SAMPLER(name) name##_sampler_entry(),
#include "sampling/samplers.def"
#undef PCMDM_SAMPLER
  };
  return entries;
}

const std::vector<SamplerInfo>& sampler_catalogue() {
  static const std::vector<SamplerInfo> infos = [] {
    std::vector<SamplerInfo> out;
    for (const auto& e : sampler_registry()) out.push_back(e.info);
    return out;
  }();
  return infos;
}

std::unique_ptr<Sampler> make_sampler(const std::string& name, const SamplerOptions& options) {
  const SamplerInfo& info = find_sampler(sampler_catalogue(), name, "--sampler");
  for (const auto& e : sampler_registry())
    if (e.info.name == info.name) return e.make(options);
  return nullptr;  // unreachable: find_sampler threw
}

void check_plan(const std::string& name, const std::vector<SegmentPlan>& segments, const SamplerOptions& options,
                int max_frames) {
  std::vector<int> lengths;
  for (const auto& s : segments) lengths.push_back(s.n_frames);
  check_plan(find_sampler(sampler_catalogue(), name, "--sampler"), lengths, options, max_frames);
}

}  // namespace pcmdm
