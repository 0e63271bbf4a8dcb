// The prompt stream of `pcmdm generate`: a --prompts JSON file, and the same bytes as one
// --prompt "text:seconds" argument.
#include "fuzz_input.h"
#include "sampling/prompt.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  pcmdm::fuzz::run(data, size, [](const std::string& bytes) { pcmdm::parse_prompts_json(bytes, "prompts.json"); });
  return pcmdm::fuzz::run(data, size, [](const std::string& bytes) { pcmdm::parse_prompt_argument(bytes); });
}
