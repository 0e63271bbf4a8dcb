#pragma once
// The prepared-dataset cache (.pcd): training loads it in seconds and never re-parses BVH/JSON/npz.
//   bytes 0..7   magic "PCMDMDS1"
//   u32          format version (1)
//   u32          0 (reserved)
//   u64          size of the JSON metadata in bytes
//   ...          JSON metadata: name, fps, skeleton, feature options, dim, lengths, splits, the
//                segments and texts of every sample, warnings (see docs/DATA.md)
//   u64          number of float32 values that follow
//   f32[...]     mean[dim], std[dim], then every clip's features, then every pair's, in order
// Little-endian. Everything is validated on load: magic, version, sizes against the file size,
// per-sample frame counts against the float count, finite values, positive std.
#include <string>

#include "data/dataset.h"

namespace pcmdm {

constexpr uint32_t kDatasetFormatVersion = 1;

void save_dataset(const std::string& path, const Dataset& dataset);  // atomic
Dataset load_dataset(const std::string& path);

// The same, on bytes in memory (`where` names them in errors).
std::string serialize_dataset(const Dataset& dataset);
Dataset parse_dataset(const std::string& bytes, const std::string& where);

}  // namespace pcmdm
