#include "io/safetensors.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

using nlohmann::json;

constexpr const char* kMetadataKey = "__metadata__";

// One header entry, before its bytes are read.
struct Entry {
  std::string name;
  std::string dtype;
  std::vector<int64_t> shape;
  uint64_t begin = 0, end = 0;
};

struct Header {
  std::vector<Entry> entries;  // sorted by begin
  std::map<std::string, std::string> metadata;
};

std::string shape_text(const std::vector<int64_t>& shape) {
  std::ostringstream s;
  s << "[";
  for (size_t i = 0; i < shape.size(); ++i) s << (i ? ", " : "") << shape[i];
  s << "]";
  return s.str();
}

uint64_t read_u64_le(const unsigned char* p) {
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

std::string u64_le(uint64_t v) {
  std::string s(8, '\0');
  for (int i = 0; i < 8; ++i) s[i] = static_cast<char>((v >> (8 * i)) & 0xff);
  return s;
}

// numel with overflow detection; -1 when the product does not fit.
int64_t checked_numel(const std::vector<int64_t>& shape) {
  int64_t n = 1;
  for (int64_t d : shape) {
    if (d != 0 && n > std::numeric_limits<int64_t>::max() / d) return -1;
    n *= d;
  }
  return n;
}

json parse_header_json(const std::string& text, const std::string& where) {
  std::vector<std::string> top_keys;  // to detect duplicate names, which json would merge
  json::parser_callback_t record = [&](int depth, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::key && depth == 1) top_keys.push_back(parsed.get<std::string>());
    return true;
  };
  json j;
  try {
    j = json::parse(text, record);
  } catch (const json::exception& e) {
    fail_input(where, std::string("safetensors header is not valid JSON: ") + e.what());
  }
  check_input(j.is_object(), where, "safetensors header must be a JSON object");
  std::set<std::string> seen;
  for (const auto& k : top_keys)
    check_input(seen.insert(k).second, where, "safetensors header names tensor '" + k + "' twice");
  return j;
}

std::map<std::string, std::string> parse_metadata(const json& m, const std::string& where) {
  check_input(m.is_object(), where, "safetensors __metadata__ must be an object of strings");
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : m.items()) {
    check_input(v.is_string(), where, "safetensors __metadata__ value '" + k + "' is not a string");
    out[k] = v.get<std::string>();
  }
  return out;
}

std::vector<int64_t> parse_int_array(const json& a, const std::string& where, const std::string& what) {
  check_input(a.is_array(), where, what + " must be an array of non-negative integers");
  std::vector<int64_t> out;
  for (const auto& v : a) {
    check_input(v.is_number_unsigned() || (v.is_number_integer() && v.get<int64_t>() >= 0), where,
                what + " must be an array of non-negative integers");
    check_input(v.get<uint64_t>() <= uint64_t(std::numeric_limits<int64_t>::max()), where,
                what + " holds a value too large");
    out.push_back(v.get<int64_t>());
  }
  return out;
}

Entry parse_entry(const std::string& name, const json& e, const std::string& where) {
  const std::string w = where + ": tensor '" + name + "'";
  check_input(e.is_object(), w, "header entry must be an object");
  for (const char* field : {"dtype", "shape", "data_offsets"})
    check_input(e.contains(field), w, std::string("header entry lacks \"") + field + "\"");
  check_input(e["dtype"].is_string(), w, "dtype must be a string");
  Entry out;
  out.name = name;
  out.dtype = e["dtype"].get<std::string>();
  out.shape = parse_int_array(e["shape"], w, "shape");
  std::vector<int64_t> offsets = parse_int_array(e["data_offsets"], w, "data_offsets");
  check_input(offsets.size() == 2, w, "data_offsets must hold two numbers [begin, end]");
  out.begin = uint64_t(offsets[0]);
  out.end = uint64_t(offsets[1]);
  check_input(
      out.begin <= out.end, w,
      "data_offsets [" + std::to_string(out.begin) + ", " + std::to_string(out.end) + "] end before they begin");
  const int64_t item = safetensors_dtype_size(out.dtype, w);
  const int64_t numel = checked_numel(out.shape);
  check_input(numel >= 0 && numel <= std::numeric_limits<int64_t>::max() / item, w,
              "shape " + shape_text(out.shape) + " is too large");
  const uint64_t need = uint64_t(numel * item);
  check_input(out.end - out.begin == need, w,
              "data_offsets [" + std::to_string(out.begin) + ", " + std::to_string(out.end) + "] hold " +
                  std::to_string(out.end - out.begin) + " bytes but shape " + shape_text(out.shape) + " of " +
                  out.dtype + " needs " + std::to_string(need));
  return out;
}

// The data must be covered exactly: sorted by begin, each range starts where the previous ended,
// the last ends at the end of the file (no overlaps, no holes, nothing hidden after the tensors).
void check_layout(const std::vector<Entry>& entries, uint64_t data_size, const std::string& where) {
  uint64_t pos = 0;
  const Entry* prev = nullptr;
  for (const Entry& e : entries) {
    if (e.begin < pos) fail_input(where, "tensors '" + prev->name + "' and '" + e.name + "' overlap in the data");
    if (e.begin > pos)
      fail_input(where, "bytes " + std::to_string(pos) + ".." + std::to_string(e.begin) +
                            " of the data belong to no tensor (a hole before '" + e.name + "')");
    if (e.end > data_size)
      fail_input(where, "tensor '" + e.name + "' ends at data byte " + std::to_string(e.end) +
                            " but the data holds only " + std::to_string(data_size) + " bytes (truncated file?)");
    pos = e.end;
    prev = &e;
  }
  if (pos != data_size)
    fail_input(where, std::to_string(data_size - pos) + " bytes after the last tensor belong to no tensor");
}

Header parse_header(const std::string& text, uint64_t data_size, const std::string& where) {
  json j = parse_header_json(text, where);
  Header h;
  for (const auto& [name, value] : j.items()) {
    if (name == kMetadataKey) {
      h.metadata = parse_metadata(value, where);
      continue;
    }
    h.entries.push_back(parse_entry(name, value, where));
  }
  std::stable_sort(h.entries.begin(), h.entries.end(), [](const Entry& a, const Entry& b) {
    return a.begin != b.begin ? a.begin < b.begin : a.end < b.end;
  });
  check_layout(h.entries, data_size, where);
  return h;
}

// Validates the 8-byte prefix against the file size; returns the header length.
uint64_t check_prefix(const unsigned char* prefix, uint64_t file_size, const std::string& where) {
  const uint64_t n = read_u64_le(prefix);
  check_input(n > 0, where, "safetensors header length is 0");
  check_input(n <= kSafeTensorsMaxHeaderBytes, where,
              "safetensors header length " + std::to_string(n) + " exceeds the limit of " +
                  std::to_string(kSafeTensorsMaxHeaderBytes) + " bytes (not a safetensors file?)");
  check_input(n <= file_size - 8, where,
              "safetensors header length " + std::to_string(n) + " exceeds the file size " + std::to_string(file_size) +
                  " (truncated or not a safetensors file?)");
  return n;
}

template <typename T>
T load_le(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));  // little-endian hosts only (x86-64, aarch64)
  return v;
}

template <typename Out, typename Convert>
std::vector<Out> convert_all(const SafeTensor& t, int64_t item, Convert convert) {
  std::vector<Out> out(size_t(t.numel()));
  check_input(t.data.size() == out.size() * size_t(item), "tensor of dtype " + t.dtype,
              "byte size does not match its shape " + shape_text(t.shape));
  for (size_t i = 0; i < out.size(); ++i) out[i] = convert(t.data.data() + i * item);
  return out;
}

template <typename Out>
std::vector<Out> as_numbers(const SafeTensor& t, bool allow_float) {
  const std::string& d = t.dtype;
  const int64_t item = safetensors_dtype_size(d, "tensor");
  auto to = [](auto v) { return static_cast<Out>(v); };
  if (allow_float) {
    if (d == "F32") return convert_all<Out>(t, item, [&](const uint8_t* p) { return to(load_le<float>(p)); });
    if (d == "F64") return convert_all<Out>(t, item, [&](const uint8_t* p) { return to(load_le<double>(p)); });
    if (d == "F16")
      return convert_all<Out>(t, item, [&](const uint8_t* p) { return to(f16_to_float(load_le<uint16_t>(p))); });
    if (d == "BF16")
      return convert_all<Out>(t, item, [&](const uint8_t* p) { return to(bf16_to_float(load_le<uint16_t>(p))); });
  }
  if (d == "I64") return convert_all<Out>(t, item, [&](const uint8_t* p) { return to(load_le<int64_t>(p)); });
  if (d == "I32") return convert_all<Out>(t, item, [&](const uint8_t* p) { return to(load_le<int32_t>(p)); });
  if (d == "I16") return convert_all<Out>(t, item, [&](const uint8_t* p) { return to(load_le<int16_t>(p)); });
  if (d == "I8") return convert_all<Out>(t, item, [&](const uint8_t* p) { return to(load_le<int8_t>(p)); });
  if (d == "U8" || d == "BOOL") return convert_all<Out>(t, item, [&](const uint8_t* p) { return to(*p); });
  if (d == "U16") return convert_all<Out>(t, item, [&](const uint8_t* p) { return to(load_le<uint16_t>(p)); });
  if (d == "U32") return convert_all<Out>(t, item, [&](const uint8_t* p) { return to(load_le<uint32_t>(p)); });
  if (d == "U64") return convert_all<Out>(t, item, [&](const uint8_t* p) { return to(load_le<uint64_t>(p)); });
  fail_input("tensor of dtype " + d, allow_float ? "cannot be converted to numbers" : "is not an integer dtype");
}

template <typename T>
SafeTensor pack(const std::string& dtype, const std::vector<T>& values, std::vector<int64_t> shape) {
  SafeTensor t;
  t.dtype = dtype;
  t.shape = std::move(shape);
  if (checked_numel(t.shape) != int64_t(values.size()))
    fail_internal("SafeTensor: " + std::to_string(values.size()) + " values do not fill shape " + shape_text(t.shape));
  t.data.resize(values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(t.data.data(), values.data(), t.data.size());
  return t;
}

}  // namespace

int64_t safetensors_dtype_size(const std::string& dtype, const std::string& where) {
  static const std::map<std::string, int64_t> sizes = {
      {"BOOL", 1}, {"U8", 1},  {"I8", 1},  {"F8_E5M2", 1}, {"F8_E4M3", 1}, {"I16", 2}, {"U16", 2}, {"F16", 2},
      {"BF16", 2}, {"I32", 4}, {"U32", 4}, {"F32", 4},     {"F64", 8},     {"I64", 8}, {"U64", 8}};
  auto it = sizes.find(dtype);
  if (it == sizes.end()) fail_input(where, "unknown safetensors dtype '" + dtype + "'");
  return it->second;
}

float f16_to_float(uint16_t h) {
  const uint32_t sign = uint32_t(h & 0x8000) << 16;
  const uint32_t exp = (h >> 10) & 0x1f;
  const uint32_t mant = h & 0x3ff;
  float f;
  if (exp == 0) {  // zero or subnormal: mant x 2^-24
    f = std::ldexp(float(mant), -24);
    return sign ? -f : f;
  }
  uint32_t bits = exp == 0x1f ? sign | 0x7f800000u | (mant << 13)  // infinity or NaN
                              : sign | ((exp - 15 + 127) << 23) | (mant << 13);
  std::memcpy(&f, &bits, 4);
  return f;
}

float bf16_to_float(uint16_t b) {
  uint32_t bits = uint32_t(b) << 16;
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

uint16_t float_to_f16(float f) {
  uint32_t x;
  std::memcpy(&x, &f, 4);
  const uint16_t sign = uint16_t((x >> 16) & 0x8000);
  const uint32_t a = x & 0x7fffffffu;
  if (a > 0x7f800000u) return sign | 0x7e00;                     // NaN
  if (a >= 0x477ff000u) return sign | 0x7c00;                    // |f| >= 65520 rounds to infinity
  if (a < 0x38800000u) {                                         // below 2^-14: subnormal half, step 2^-24
    const float m = std::nearbyint(std::fabs(f) * 16777216.0f);  // exact scaling, ties to even
    return sign | uint16_t(m);
  }
  uint32_t h = ((((a >> 23) - 127 + 15) << 10) | ((a & 0x7fffff) >> 13));
  const uint32_t rest = a & 0x1fff;
  if (rest > 0x1000 || (rest == 0x1000 && (h & 1))) ++h;  // round to nearest even
  return sign | uint16_t(h);
}

uint16_t float_to_bf16(float f) {
  uint32_t x;
  std::memcpy(&x, &f, 4);
  if ((x & 0x7fffffffu) > 0x7f800000u) return uint16_t((x >> 16) | 0x40);  // keep NaN a NaN
  x += 0x7fff + ((x >> 16) & 1);                                           // round to nearest even
  return uint16_t(x >> 16);
}

int64_t SafeTensor::numel() const { return checked_numel(shape); }
std::vector<float> SafeTensor::as_float() const { return as_numbers<float>(*this, true); }
std::vector<double> SafeTensor::as_double() const { return as_numbers<double>(*this, true); }
std::vector<int64_t> SafeTensor::as_int64() const { return as_numbers<int64_t>(*this, false); }

SafeTensor SafeTensor::from_float(const std::vector<float>& v, std::vector<int64_t> shape) {
  return pack("F32", v, std::move(shape));
}
SafeTensor SafeTensor::from_double(const std::vector<double>& v, std::vector<int64_t> shape) {
  return pack("F64", v, std::move(shape));
}
SafeTensor SafeTensor::from_int64(const std::vector<int64_t>& v, std::vector<int64_t> shape) {
  return pack("I64", v, std::move(shape));
}
SafeTensor SafeTensor::from_int32(const std::vector<int32_t>& v, std::vector<int64_t> shape) {
  return pack("I32", v, std::move(shape));
}

const SafeTensor& SafeTensorsFile::at(const std::string& name, const std::string& where) const {
  auto it = tensors.find(name);
  if (it == tensors.end()) fail_input(where, "missing tensor '" + name + "'");
  return it->second;
}

SafeTensorsFile parse_safetensors(const std::string& bytes, const std::string& where) {
  check_input(bytes.size() >= 8, where,
              "file of " + std::to_string(bytes.size()) + " bytes is too short for a safetensors header");
  const auto* raw = reinterpret_cast<const unsigned char*>(bytes.data());
  const uint64_t n = check_prefix(raw, bytes.size(), where);
  const uint64_t data_start = 8 + n;
  Header h = parse_header(bytes.substr(8, n), bytes.size() - data_start, where);
  SafeTensorsFile out;
  out.metadata = std::move(h.metadata);
  for (const Entry& e : h.entries) {
    SafeTensor& t = out.tensors[e.name];
    t.dtype = e.dtype;
    t.shape = e.shape;
    t.data.assign(raw + data_start + e.begin, raw + data_start + e.end);
  }
  return out;
}

std::string serialize_safetensors(const SafeTensorsFile& file) {
  json header = json::object();
  uint64_t offset = 0;
  for (const auto& [name, t] : file.tensors) {
    if (name == kMetadataKey) fail_internal("safetensors: '__metadata__' cannot name a tensor");
    const int64_t need = t.numel() * safetensors_dtype_size(t.dtype, "tensor '" + name + "'");
    if (t.numel() < 0 || int64_t(t.data.size()) != need)
      fail_internal("safetensors: tensor '" + name + "' holds " + std::to_string(t.data.size()) + " bytes but shape " +
                    shape_text(t.shape) + " of " + t.dtype + " needs " + std::to_string(need));
    header[name] = {{"dtype", t.dtype}, {"shape", t.shape}, {"data_offsets", {offset, offset + t.data.size()}}};
    offset += t.data.size();
  }
  if (!file.metadata.empty()) header[kMetadataKey] = file.metadata;
  std::string text = header.dump();
  text.append((8 - text.size() % 8) % 8, ' ');  // keeps the data 8-byte aligned
  std::string out = u64_le(text.size()) + text;
  out.reserve(out.size() + offset);
  for (const auto& [name, t] : file.tensors) out.append(reinterpret_cast<const char*>(t.data.data()), t.data.size());
  return out;
}

SafeTensorsFile read_safetensors(const std::string& path, const std::function<bool(const std::string&)>& want) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail_input(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) fail_input(path, "is a directory, expected a .safetensors file");
  const uint64_t file_size = std::filesystem::file_size(path, ec);
  if (ec) fail_input(path, "cannot read the file size: " + ec.message());
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_input(path, "cannot open for reading");
  check_input(file_size >= 8, path,
              "file of " + std::to_string(file_size) + " bytes is too short for a safetensors header");
  unsigned char prefix[8];
  in.read(reinterpret_cast<char*>(prefix), 8);
  const uint64_t n = check_prefix(prefix, file_size, path);
  std::string text(n, '\0');
  in.read(text.data(), std::streamsize(n));
  check_input(bool(in), path, "could not read the safetensors header");
  Header h = parse_header(text, file_size - 8 - n, path);
  SafeTensorsFile out;
  out.metadata = std::move(h.metadata);
  for (const Entry& e : h.entries) {
    if (want && !want(e.name)) continue;
    SafeTensor& t = out.tensors[e.name];
    t.dtype = e.dtype;
    t.shape = e.shape;
    t.data.resize(e.end - e.begin);
    in.seekg(std::streamoff(8 + n + e.begin));
    in.read(reinterpret_cast<char*>(t.data.data()), std::streamsize(t.data.size()));
    check_input(bool(in), path, "could not read the data of tensor '" + e.name + "'");
  }
  return out;
}

void write_safetensors(const std::string& path, const SafeTensorsFile& file) {
  write_file_atomic(path, serialize_safetensors(file));
}

}  // namespace pcmdm
