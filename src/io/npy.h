#pragma once
// NumPy .npy arrays and .npz archives (zip of .npy), in plain C++ (no LibTorch).
// Supported: little-endian float32/float64/int32/int64/uint8/bool and fixed-width unicode strings
// ('<U<n>', read only as strings, e.g. AMASS "gender"), C order, header versions 1.0/2.0/3.0.
// Refused with a clear error naming the input: Fortran order, pickled object arrays, big-endian
// data, headers over 64 KiB, truncated data, shapes that overflow or disagree with the byte count.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace pcmdm {

enum class NpyDtype { Float32, Float64, Int32, Int64, UInt8, Bool, Unicode };

struct NpyArray {
  NpyDtype dtype = NpyDtype::Float32;
  std::vector<int64_t> shape;
  std::vector<uint8_t> data;  // raw little-endian bytes, C order
  int64_t string_chars = 0;   // Unicode only: UTF-32 code units per element ('<U6' -> 6)

  int64_t item_bytes() const;

  int64_t size() const;                   // number of elements
  std::vector<double> as_double() const;  // any numeric dtype converted
  std::vector<float> as_float() const;
  std::vector<int64_t> as_int64() const;
  std::vector<std::string> as_strings() const;  // Unicode only, as UTF-8 (trailing NULs cut)
  static NpyArray from_float(const std::vector<float>& v, std::vector<int64_t> shape);
  static NpyArray from_double(const std::vector<double>& v, std::vector<int64_t> shape);
  static NpyArray from_int64(const std::vector<int64_t>& v, std::vector<int64_t> shape);
};

// `where` names the input in error messages (a path, or "npz:member").
NpyArray parse_npy(const std::string& bytes, const std::string& where);
std::string serialize_npy(const NpyArray& a);
NpyArray read_npy(const std::string& path);
void write_npy(const std::string& path, const NpyArray& a);  // atomic

std::map<std::string, NpyArray> parse_npz(const std::string& bytes, const std::string& where);
std::map<std::string, NpyArray> read_npz(const std::string& path);
// Stored (uncompressed) members "<name>.npy", as numpy.savez writes them.
std::string serialize_npz(const std::map<std::string, NpyArray>& arrays);
void write_npz(const std::string& path, const std::map<std::string, NpyArray>& arrays);  // atomic

}  // namespace pcmdm
