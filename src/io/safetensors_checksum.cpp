#include "io/safetensors_checksum.h"

#include <zlib.h>

namespace pcmdm {

uint32_t safetensors_checksum(const SafeTensorsFile& file) {
  uLong crc = crc32(0L, Z_NULL, 0);
  for (const auto& [name, t] : file.tensors) {  // std::map: name order
    crc = crc32(crc, reinterpret_cast<const Bytef*>(name.data()), uInt(name.size()));
    crc = crc32(crc, t.data.data(), uInt(t.data.size()));
  }
  return uint32_t(crc);
}

}  // namespace pcmdm
