#pragma once
// The safetensors format (Hugging Face), in plain C++ (no LibTorch):
//   [8 bytes: header length N, little-endian u64] [N bytes: JSON header] [raw tensor data]
// The header maps each tensor name to {"dtype", "shape", "data_offsets": [begin, end]} (offsets
// relative to the start of the data) and may hold "__metadata__", a map of strings to strings.
// Parsing is strict: the data must be indexed entirely, without holes or overlaps, and every byte
// range must be exactly shape product x dtype size. Used for text-encoder weights (CLIP) and for
// the project's own checkpoints.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace pcmdm {

// Header size accepted by the parser (the reference implementation uses the same bound).
constexpr uint64_t kSafeTensorsMaxHeaderBytes = 100'000'000;

struct SafeTensor {
  std::string dtype = "F32";   // "F32", "F16", "BF16", "F64", "I64", "I32", "I16", "I8", "U8", "BOOL", ...
  std::vector<int64_t> shape;  // {} is a scalar (one element)
  std::vector<uint8_t> data;   // raw little-endian bytes, C order

  int64_t numel() const;
  // Any numeric dtype, converted element by element (F16/BF16 exactly, integers by value).
  std::vector<float> as_float() const;
  std::vector<double> as_double() const;
  std::vector<int64_t> as_int64() const;  // integer and BOOL dtypes only

  static SafeTensor from_float(const std::vector<float>& values, std::vector<int64_t> shape);
  static SafeTensor from_double(const std::vector<double>& values, std::vector<int64_t> shape);
  static SafeTensor from_int64(const std::vector<int64_t>& values, std::vector<int64_t> shape);
  static SafeTensor from_int32(const std::vector<int32_t>& values, std::vector<int64_t> shape);
};

struct SafeTensorsFile {
  std::map<std::string, SafeTensor> tensors;
  std::map<std::string, std::string> metadata;  // the optional "__metadata__"

  bool has(const std::string& name) const { return tensors.count(name) != 0; }
  // The named tensor; throws BadInput "<where>: missing tensor 'name'" when absent.
  const SafeTensor& at(const std::string& name, const std::string& where) const;
};

// Bytes per element of a safetensors dtype; throws BadInput naming `where` for an unknown dtype.
int64_t safetensors_dtype_size(const std::string& dtype, const std::string& where);

// IEEE half and bfloat16 <-> float (round to nearest even; NaN and infinities preserved).
float f16_to_float(uint16_t h);
float bf16_to_float(uint16_t b);
uint16_t float_to_f16(float f);
uint16_t float_to_bf16(float f);

// `where` names the input in error messages (normally the path).
SafeTensorsFile parse_safetensors(const std::string& bytes, const std::string& where);
std::string serialize_safetensors(const SafeTensorsFile& file);

// Reads from disk without holding the whole file twice in memory. `want`, when given, selects the
// tensors to load by name (the others are validated but skipped: e.g. only "text_model." of a
// full CLIP checkpoint).
SafeTensorsFile read_safetensors(const std::string& path, const std::function<bool(const std::string&)>& want = {});
void write_safetensors(const std::string& path, const SafeTensorsFile& file);  // atomic

}  // namespace pcmdm
