#pragma once
// Every sampler the program knows, listed once in samplers.def. Help texts, request validation,
// serve's session samplers and `eval --samplers all` are all derived from this list.
#include <memory>
#include <string>
#include <vector>

#include "sampling/sampler.h"
#include "sampling/sampler_info.h"

namespace pcmdm {

struct SamplerEntry {
  SamplerInfo info;
  std::unique_ptr<Sampler> (*make)(const SamplerOptions& options);
};

// What a sampler's <name>_sampler_entry() returns: its info and a factory.
template <class ConcreteSampler>
SamplerEntry entry_of(SamplerInfo info) {
  return {std::move(info),
          [](const SamplerOptions& o) -> std::unique_ptr<Sampler> { return std::make_unique<ConcreteSampler>(o); }};
}

const std::vector<SamplerEntry>& sampler_registry();
const std::vector<SamplerInfo>& sampler_catalogue();  // the registry's infos, in its order

// The sampler called `name`; BadInput naming --sampler and the choices otherwise.
std::unique_ptr<Sampler> make_sampler(const std::string& name, const SamplerOptions& options);
// check_plan (sampler_info.h) for the registered sampler `name` on a plan's lengths.
void check_plan(const std::string& name, const std::vector<SegmentPlan>& segments, const SamplerOptions& options,
                int max_frames);

}  // namespace pcmdm
