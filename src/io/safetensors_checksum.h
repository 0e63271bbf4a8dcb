#pragma once
// The CRC-32 a model or evaluator folder records in its weights' metadata ("pcmdm.crc32") and
// checks on loading: over every tensor's name and bytes, in name order.
#include <cstdint>

#include "io/safetensors.h"

namespace pcmdm {

uint32_t safetensors_checksum(const SafeTensorsFile& file);

}  // namespace pcmdm
