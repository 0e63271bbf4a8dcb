#include "sampling/sampler_info.h"

#include "util/error.h"

namespace pcmdm {

std::string joined_names(const std::vector<SamplerInfo>& samplers, const std::string& separator) {
  std::string out;
  for (const auto& s : samplers) out += (out.empty() ? "" : separator) + s.name;
  return out;
}

std::vector<std::string> names_of(const std::vector<SamplerInfo>& samplers, bool streaming_only) {
  std::vector<std::string> out;
  for (const auto& s : samplers)
    if (s.streams || !streaming_only) out.push_back(s.name);
  return out;
}

const SamplerInfo& find_sampler(const std::vector<SamplerInfo>& samplers, const std::string& name,
                                const std::string& where) {
  for (const auto& s : samplers)
    if (s.name == name) return s;
  fail_input(where, "unknown sampler '" + name + "' (expected " + joined_names(samplers, ", ") + ")");
}

void check_plan(const SamplerInfo& sampler, const std::vector<int>& lengths, const SamplerOptions& options,
                int max_frames) {
  check_input(!lengths.empty(), "prompts", "at least one prompt is needed");
  if (sampler.check_options) sampler.check_options(options);
  for (size_t i = 0; i < lengths.size(); ++i) {
    const std::string where = "prompt " + std::to_string(i + 1);
    check_input(lengths[i] >= 1, where, "length must be at least one frame");
    const int frames = sampler.window_frames ? sampler.window_frames(i, lengths, options) : lengths[i];
    check_input(frames <= max_frames, where,
                std::to_string(lengths[i]) + " frames is longer than the model supports (" +
                    std::to_string(max_frames) + " frames including sampler margins)");
  }
}

}  // namespace pcmdm
