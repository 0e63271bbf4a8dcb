// parse_safetensors, the conversion of every tensor, and serialize_safetensors round trips.
#include "fuzz_input.h"
#include "io/safetensors.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return pcmdm::fuzz::run(data, size, [](const std::string& bytes) {
    const pcmdm::SafeTensorsFile f = pcmdm::parse_safetensors(bytes, "fuzz.safetensors");
    for (const auto& [name, t] : f.tensors) {
      if (t.dtype.rfind("F8", 0) == 0) continue;  // stored, never converted
      t.as_double();
    }
    const pcmdm::SafeTensorsFile g = pcmdm::parse_safetensors(pcmdm::serialize_safetensors(f), "written");
    if (g.tensors.size() != f.tensors.size() || g.metadata != f.metadata)
      pcmdm::fuzz::finding("serialize_safetensors does not round trip");
  });
}
