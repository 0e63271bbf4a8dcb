#include "train/checkpoint_integrity.h"

#include <zlib.h>

#include "util/error.h"

namespace pcmdm {
namespace {

void check_entry(const SafeTensorsFile& f, const std::string& name, const std::string& dtype,
                 const std::vector<int64_t>& shape, const std::string& where) {
  check_input(f.has(name), where, "missing tensor '" + name + "'");
  const SafeTensor& t = f.tensors.at(name);
  check_input(t.dtype == dtype && t.shape == shape, where,
              "tensor '" + name + "' must be " + dtype + " of " + std::to_string(shape.size()) + " dimensions" +
                  (shape.empty() ? "" : " [" + std::to_string(shape[0]) + "]"));
}

}  // namespace

uint32_t safetensors_checksum(const SafeTensorsFile& file) {
  uLong crc = crc32(0L, Z_NULL, 0);
  for (const auto& [name, t] : file.tensors) {  // std::map: name order
    crc = crc32_z(crc, reinterpret_cast<const Bytef*>(name.data()), name.size());
    crc = crc32_z(crc, t.data.data(), t.data.size());
  }
  return uint32_t(crc);
}

void verify_checkpoint(const SafeTensorsFile& f, const std::string& where) {
  auto meta = [&](const char* key) {
    auto it = f.metadata.find(key);
    return it == f.metadata.end() ? std::string() : it->second;
  };
  check_input(meta("format") == kCheckpointFormat, where, "not a pcmdm training checkpoint (format)");
  check_input(meta("pcmdm.crc32") == std::to_string(safetensors_checksum(f)), where,
              "checksum mismatch: the checkpoint is corrupted");
  check_entry(f, "train.step", "I64", {}, where);
  check_entry(f, "train.rng", "I64", {4}, where);
  check_entry(f, "train.seconds", "F64", {}, where);
}

}  // namespace pcmdm
