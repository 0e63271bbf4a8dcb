#pragma once
// The JSON bodies of the HTTP API, parsed strictly: wrong types, out-of-range values and unknown
// fields are BadInput errors naming the field (answered as 400 {"error": "..."}). Plain C++ (no
// LibTorch): fuzz/fuzz_http_request.cpp runs these parsers on their own. `samplers` is the
// catalogue the names are checked against (the server passes sampler_catalogue()).
#include <cstdint>
#include <string>
#include <vector>

#include "sampling/generation_options.h"
#include "sampling/sampler_info.h"
#include "sampling/prompt.h"
#include "serve/serve_limits.h"

namespace pcmdm {

// POST /api/generate
struct GenerateRequest {
  std::vector<Prompt> prompts;
  GenerationOptions options;
  std::string format = "json";  // "json", or a motion_formats() name: the file as a download
};
GenerateRequest parse_generate_request(const std::string& body, const ServeLimits& limits, uint64_t default_seed,
                                       const std::vector<SamplerInfo>& samplers);

// POST /api/sessions: fixed for the session's lifetime.
struct SessionSettings {
  std::string sampler = "inpainting";  // one that streams (SamplerInfo::streams)
  int steps = 20;                      // ServeLimits::default_steps
  bool ddim = false;
  double guidance_scale = 2.0;
  uint64_t seed = 0;
  int inpaint_frames = 2;  // k (inpainting only)
  int revise_frames = 0;   // r: frames of the previous segment each new one may revise
};
SessionSettings parse_session_request(const std::string& body, const ServeLimits& limits, uint64_t default_seed,
                                      const std::vector<SamplerInfo>& samplers);

// POST /api/sessions/{id}/prompts: {"text": "...", "seconds": 2}
Prompt parse_prompt_request(const std::string& body, const ServeLimits& limits);

}  // namespace pcmdm
