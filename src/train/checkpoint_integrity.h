#pragma once
// Whether a parsed checkpoint file can be trusted, before any tensor is built from it: the format
// tag, the crc32 of every tensor, and the progress entries a resume reads. Plain C++ (no
// LibTorch), so that fuzz/fuzz_checkpoint.cpp can run it on hostile bytes.
#include <cstdint>
#include <string>

#include "io/safetensors.h"

namespace pcmdm {

constexpr const char* kCheckpointFormat = "pcmdm-checkpoint-1";

uint32_t safetensors_checksum(const SafeTensorsFile& file);  // crc32 of names and bytes, name order

// BadInput naming `where` when the format is not a pcmdm checkpoint, the checksum disagrees, or
// train.step / train.rng / train.seconds are missing or of the wrong dtype or shape.
void verify_checkpoint(const SafeTensorsFile& file, const std::string& where);

}  // namespace pcmdm
