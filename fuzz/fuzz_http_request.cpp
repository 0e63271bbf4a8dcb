// The JSON bodies `pcmdm serve` accepts. The first byte picks the endpoint (POST /api/generate,
// POST /api/sessions, POST /api/sessions/{id}/prompts); the rest is the body. The parsers check
// sampler names against a catalogue they are given; this one has a sampler that streams and one
// that does not, like the real registry (which would bring LibTorch in).
#include "fuzz_input.h"
#include "serve/api_requests.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const std::vector<pcmdm::SamplerInfo> samplers = [] {
    pcmdm::SamplerInfo streams, whole;
    streams.name = "inpainting";
    streams.streams = true;
    whole.name = "compositional";
    whole.why_not_streams = "samples the whole stream at once";
    return std::vector<pcmdm::SamplerInfo>{streams, whole};
  }();
  const uint8_t endpoint = data[0] % 3;
  return pcmdm::fuzz::run(data + 1, size - 1, [endpoint](const std::string& body) {
    const pcmdm::ServeLimits limits;
    if (endpoint == 0) pcmdm::parse_generate_request(body, limits, 7, samplers);
    if (endpoint == 1) pcmdm::parse_session_request(body, limits, 7, samplers);
    if (endpoint == 2) pcmdm::parse_prompt_request(body, limits);
  });
}
