#pragma once
// How one stream is generated: the sampler, its schedule and its options. Plain C++ (no LibTorch),
// shared by the command line and the HTTP request parser.
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "sampling/sampler_options.h"

namespace pcmdm {

struct GenerationOptions {
  std::string sampler = "compositional";
  int steps = 1000;             // 1000 = the full chain; fewer = respaced (improved-DDPM)
  bool ddim = false;            // DDIM instead of ancestral sampling on the respaced chain
  double guidance_scale = 2.0;  // s, Eq. 5
  SamplerOptions sampler_options;
  uint64_t seed = 0;
  // Closed-vocabulary encoders: read unknown words through WordNet (sampling/prompt_words.h)
  // unless strict, and tell each reading to on_notice before sampling starts.
  bool strict_words = false;
  std::function<void(const std::string&)> on_notice;
};

// {"sampler", "steps", "ddim", "guidance", "seed", "transition_frames", "inpaint_frames"}: how a
// motion was made, as segments.json and POST /api/generate's answer record it.
nlohmann::json settings_json(const GenerationOptions& o);

}  // namespace pcmdm
