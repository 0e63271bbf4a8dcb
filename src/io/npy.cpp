// The .npy format (NEP 1): magic "\x93NUMPY", version (major, minor), header length (uint16 for
// 1.0, uint32 for 2.0/3.0), an ASCII Python dict literal {'descr', 'fortran_order', 'shape'}
// padded with spaces to a 64-byte boundary and ended by '\n', then the raw C-order data.
#include "io/npy.h"

#include <cctype>
#include <cstring>
#include <limits>
#include <type_traits>

#include "util/atomic_file.h"
#include "util/error.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "npy.cpp assumes a little-endian host");

namespace pcmdm {

namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr size_t kMagicLen = 6;
constexpr size_t kMaxHeaderBytes = 64 * 1024;

int64_t dtype_bytes(NpyDtype d, int64_t string_chars) {
  switch (d) {
    case NpyDtype::Float32:
      return 4;
    case NpyDtype::Float64:
      return 8;
    case NpyDtype::Int32:
      return 4;
    case NpyDtype::Int64:
      return 8;
    case NpyDtype::UInt8:
      return 1;
    case NpyDtype::Bool:
      return 1;
    case NpyDtype::Unicode:
      return 4 * string_chars;
  }
  fail_internal("npy: unknown dtype");
}

std::string dtype_descr(const NpyArray& a) {
  switch (a.dtype) {
    case NpyDtype::Float32:
      return "<f4";
    case NpyDtype::Float64:
      return "<f8";
    case NpyDtype::Int32:
      return "<i4";
    case NpyDtype::Int64:
      return "<i8";
    case NpyDtype::UInt8:
      return "|u1";
    case NpyDtype::Bool:
      return "|b1";
    case NpyDtype::Unicode:
      return "<U" + std::to_string(a.string_chars);
  }
  fail_internal("npy: unknown dtype");
}

// Reads the header dict, a Python literal, with just the grammar numpy writes.
class HeaderParser {
 public:
  HeaderParser(const std::string& text, const std::string& where) : s_(text), where_(where) {}

  void parse(NpyArray& out) {
    bool have_descr = false, have_order = false, have_shape = false;
    expect('{');
    skip_ws();
    while (peek() != '}') {
      const std::string key = string_literal();
      expect(':');
      if (key == "descr") {
        skip_ws();
        check(peek() == '\'' || peek() == '"', "structured dtypes are not supported");
        set_dtype(string_literal(), out);
        have_descr = true;
      } else if (key == "fortran_order") {
        check(!boolean(), "Fortran-order arrays are not supported (save with C order)");
        have_order = true;
      } else if (key == "shape") {
        out.shape = tuple();
        have_shape = true;
      } else {
        fail("unexpected header key '" + key + "'");
      }
      skip_ws();
      if (peek() == ',') {
        ++pos_;
        skip_ws();
      } else {
        check(peek() == '}', "expected ',' or '}'");
      }
    }
    check(have_descr && have_order && have_shape, "header lacks one of 'descr', 'fortran_order', 'shape'");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { fail_input(where_, "npy header: " + what); }
  void check(bool cond, const std::string& what) const {
    if (!cond) fail(what);
  }
  char peek() const { return pos_ < s_.size() ? s_[pos_] : '\0'; }
  void skip_ws() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  void expect(char c) {
    skip_ws();
    check(peek() == c, std::string("expected '") + c + "'");
    ++pos_;
  }
  std::string string_literal() {
    skip_ws();
    const char quote = peek();
    check(quote == '\'' || quote == '"', "expected a quoted string");
    const size_t end = s_.find(quote, pos_ + 1);
    check(end != std::string::npos, "unterminated string");
    std::string v = s_.substr(pos_ + 1, end - pos_ - 1);
    pos_ = end + 1;
    return v;
  }
  bool boolean() {
    skip_ws();
    if (s_.compare(pos_, 4, "True") == 0) return pos_ += 4, true;
    if (s_.compare(pos_, 5, "False") == 0) return pos_ += 5, false;
    fail("expected True or False");
  }
  std::vector<int64_t> tuple() {
    expect('(');
    std::vector<int64_t> dims;
    while (true) {
      skip_ws();
      if (peek() == ')') break;
      check(std::isdigit(static_cast<unsigned char>(peek())), "shape entries must be non-negative integers");
      int64_t v = 0;
      while (std::isdigit(static_cast<unsigned char>(peek()))) {
        check(!__builtin_mul_overflow(v, 10, &v) && !__builtin_add_overflow(v, peek() - '0', &v),
              "shape entry too large");
        ++pos_;
      }
      if (peek() == 'L') ++pos_;  // Python 2 long literal
      dims.push_back(v);
      skip_ws();
      if (peek() == ',')
        ++pos_;
      else
        check(peek() == ')', "expected ',' or ')' in shape");
    }
    ++pos_;
    return dims;
  }
  void set_dtype(const std::string& descr, NpyArray& out) const {
    check(descr.size() >= 2, "unknown dtype '" + descr + "'");
    const char order = descr[0];
    const std::string type = descr.substr(1);
    check(order != '>', "big-endian data ('" + descr + "') is not supported");
    check(order == '<' || order == '|' || order == '=', "unknown dtype '" + descr + "'");
    check(type != "O", "object arrays (pickled Python data) are refused");
    if (type == "f4")
      out.dtype = NpyDtype::Float32;
    else if (type == "f8")
      out.dtype = NpyDtype::Float64;
    else if (type == "i4")
      out.dtype = NpyDtype::Int32;
    else if (type == "i8")
      out.dtype = NpyDtype::Int64;
    else if (type == "u1")
      out.dtype = NpyDtype::UInt8;
    else if (type == "b1")
      out.dtype = NpyDtype::Bool;
    else if (type[0] == 'U' && type.size() > 1 && type.size() <= 8 &&
             type.find_first_not_of("0123456789", 1) == std::string::npos) {
      out.dtype = NpyDtype::Unicode;
      out.string_chars = std::stoll(type.substr(1));
      // Zero-width strings take no bytes, so no data could bound how many a shape claims (an
      // empty header-only file would declare billions); numpy itself stores '' as <U1.
      check(out.string_chars >= 1, "zero-width strings ('" + descr + "') are not supported");
    } else {
      fail("unsupported dtype '" + descr + "'");
    }
    const bool multibyte = dtype_bytes(out.dtype, out.string_chars) > 1 || out.dtype == NpyDtype::Unicode;
    check(!(multibyte && order == '|'), "unknown dtype '" + descr + "'");
  }

  const std::string& s_;
  const std::string& where_;
  size_t pos_ = 0;
};

uint32_t read_le(const std::string& bytes, size_t at, size_t n) {
  uint32_t v = 0;
  for (size_t i = 0; i < n; ++i) v |= uint32_t(static_cast<uint8_t>(bytes[at + i])) << (8 * i);
  return v;
}

template <typename T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

// A float converted to an integer type must fit it (the conversion is undefined otherwise).
template <typename Out>
Out from_floating(double v) {
  if constexpr (std::is_integral_v<Out>) {
    if (!(v >= -9.2233720368547748e18 && v < 9.2233720368547748e18))
      fail_input("npy array", "holds a value that is not representable as an integer");
  }
  return static_cast<Out>(v);
}

template <typename Out>
std::vector<Out> convert(const NpyArray& a) {
  const int64_t n = a.size();
  std::vector<Out> out(static_cast<size_t>(n));
  const uint8_t* p = a.data.data();
  for (int64_t i = 0; i < n; ++i) {
    switch (a.dtype) {
      case NpyDtype::Float32:
        out[i] = from_floating<Out>(load<float>(p + 4 * i));
        break;
      case NpyDtype::Float64:
        out[i] = from_floating<Out>(load<double>(p + 8 * i));
        break;
      case NpyDtype::Int32:
        out[i] = static_cast<Out>(load<int32_t>(p + 4 * i));
        break;
      case NpyDtype::Int64:
        out[i] = static_cast<Out>(load<int64_t>(p + 8 * i));
        break;
      case NpyDtype::UInt8:
        out[i] = static_cast<Out>(p[i]);
        break;
      case NpyDtype::Bool:
        out[i] = static_cast<Out>(p[i] != 0);
        break;
      case NpyDtype::Unicode:
        fail_input("npy array", "holds strings, expected numbers");
    }
  }
  return out;
}

template <typename T>
NpyArray from_values(NpyDtype dtype, const std::vector<T>& v, std::vector<int64_t> shape) {
  NpyArray a;
  a.dtype = dtype;
  a.shape = std::move(shape);
  if (a.size() != static_cast<int64_t>(v.size()))
    fail_internal("NpyArray: shape holds " + std::to_string(a.size()) + " elements, given " + std::to_string(v.size()));
  a.data.resize(v.size() * sizeof(T));
  if (!v.empty()) std::memcpy(a.data.data(), v.data(), a.data.size());
  return a;
}

}  // namespace

int64_t NpyArray::item_bytes() const { return dtype_bytes(dtype, string_chars); }

int64_t NpyArray::size() const {
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  return n;
}

std::vector<double> NpyArray::as_double() const { return convert<double>(*this); }
std::vector<float> NpyArray::as_float() const { return convert<float>(*this); }
std::vector<int64_t> NpyArray::as_int64() const { return convert<int64_t>(*this); }

static void append_utf8(std::string& out, uint32_t c) {
  if (c < 0x80) {
    out += char(c);
  } else if (c < 0x800) {
    out += char(0xC0 | (c >> 6));
    out += char(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += char(0xE0 | (c >> 12));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  } else {
    out += char(0xF0 | (c >> 18));
    out += char(0x80 | ((c >> 12) & 0x3F));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  }
}

std::vector<std::string> NpyArray::as_strings() const {
  if (dtype != NpyDtype::Unicode) fail_input("npy array", "holds numbers, expected strings");
  std::vector<std::string> out(static_cast<size_t>(size()));
  for (size_t i = 0; i < out.size(); ++i) {
    for (int64_t k = 0; k < string_chars; ++k) {
      const uint32_t c = load<uint32_t>(data.data() + 4 * (i * string_chars + k));
      if (c == 0) break;
      append_utf8(out[i], c);
    }
  }
  return out;
}

NpyArray NpyArray::from_float(const std::vector<float>& v, std::vector<int64_t> shape) {
  return from_values(NpyDtype::Float32, v, std::move(shape));
}
NpyArray NpyArray::from_double(const std::vector<double>& v, std::vector<int64_t> shape) {
  return from_values(NpyDtype::Float64, v, std::move(shape));
}
NpyArray NpyArray::from_int64(const std::vector<int64_t>& v, std::vector<int64_t> shape) {
  return from_values(NpyDtype::Int64, v, std::move(shape));
}

NpyArray parse_npy(const std::string& bytes, const std::string& where) {
  check_input(bytes.size() >= kMagicLen + 2 && bytes.compare(0, kMagicLen, kMagic, kMagicLen) == 0, where,
              "not a .npy file (missing the \\x93NUMPY magic)");
  const int major = static_cast<uint8_t>(bytes[6]);
  check_input(
      major >= 1 && major <= 3, where,
      "unsupported .npy version " + std::to_string(major) + "." + std::to_string(static_cast<uint8_t>(bytes[7])));
  const size_t len_bytes = major == 1 ? 2 : 4;
  const size_t prefix = kMagicLen + 2 + len_bytes;
  check_input(bytes.size() >= prefix, where, "truncated .npy header");
  const size_t header_len = read_le(bytes, kMagicLen + 2, len_bytes);
  check_input(header_len <= kMaxHeaderBytes, where,
              "npy header of " + std::to_string(header_len) + " bytes exceeds the 64 KiB limit");
  check_input(bytes.size() >= prefix + header_len, where, "truncated .npy header");

  NpyArray a;
  HeaderParser(bytes.substr(prefix, header_len), where).parse(a);

  int64_t count = 1, nbytes = 0;
  for (int64_t d : a.shape)
    check_input(!__builtin_mul_overflow(count, d, &count), where, "shape element count overflows");
  check_input(!__builtin_mul_overflow(count, a.item_bytes(), &nbytes), where, "shape byte count overflows");
  const uint64_t available = bytes.size() - prefix - header_len;
  check_input(
      uint64_t(nbytes) <= available, where,
      "truncated data: shape needs " + std::to_string(nbytes) + " bytes, file has " + std::to_string(available));
  check_input(uint64_t(nbytes) == available, where,
              "shape needs " + std::to_string(nbytes) + " data bytes but the file has " + std::to_string(available));
  a.data.assign(bytes.begin() + (prefix + header_len), bytes.end());
  return a;
}

std::string serialize_npy(const NpyArray& a) {
  if (a.size() * a.item_bytes() != static_cast<int64_t>(a.data.size()))
    fail_internal("serialize_npy: data size disagrees with shape");
  std::string dict = "{'descr': '" + dtype_descr(a) + "', 'fortran_order': False, 'shape': (";
  for (size_t i = 0; i < a.shape.size(); ++i) {
    dict += std::to_string(a.shape[i]);
    if (a.shape.size() == 1 || i + 1 < a.shape.size()) dict += ",";
    if (i + 1 < a.shape.size()) dict += " ";
  }
  dict += "), }";
  const bool v1 = dict.size() + 1 + kMagicLen + 4 <= 65535;
  const size_t prefix = kMagicLen + 2 + (v1 ? 2 : 4);
  const size_t total = (prefix + dict.size() + 1 + 63) / 64 * 64;
  const size_t header_len = total - prefix;
  std::string out(kMagic, kMagicLen);
  out += char(v1 ? 1 : 2);
  out += char(0);
  for (size_t i = 0; i < (v1 ? 2u : 4u); ++i) out += char((header_len >> (8 * i)) & 0xFF);
  out += dict;
  out.append(header_len - dict.size() - 1, ' ');
  out += '\n';
  out.append(reinterpret_cast<const char*>(a.data.data()), a.data.size());
  return out;
}

NpyArray read_npy(const std::string& path) { return parse_npy(read_file(path), path); }

void write_npy(const std::string& path, const NpyArray& a) { write_file_atomic(path, serialize_npy(a)); }

}  // namespace pcmdm
