// A training checkpoint as `pcmdm train --resume` reads it, up to the point where tensors are
// built: the safetensors container, then the format, checksum and progress checks.
#include "fuzz_input.h"
#include "io/safetensors.h"
#include "train/checkpoint_integrity.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return pcmdm::fuzz::run(data, size, [](const std::string& bytes) {
    const pcmdm::SafeTensorsFile f = pcmdm::parse_safetensors(bytes, "checkpoint-00000001.safetensors");
    pcmdm::verify_checkpoint(f, "checkpoint-00000001.safetensors");
    f.tensors.at("train.rng").as_int64();
    f.tensors.at("train.seconds").as_double();
  });
}
