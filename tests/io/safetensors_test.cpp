#include "io/safetensors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

const std::string kWhere = "model.safetensors";

std::string u64_le(uint64_t v) {
  std::string s(8, '\0');
  for (int i = 0; i < 8; ++i) s[i] = char((v >> (8 * i)) & 0xff);
  return s;
}

// A file from a header text and raw data, written the way the format says.
std::string make_file(const std::string& header, const std::string& data) {
  return u64_le(header.size()) + header + data;
}

std::string floats(std::initializer_list<float> v) {
  std::string s(v.size() * 4, '\0');
  std::memcpy(s.data(), v.begin(), s.size());
  return s;
}

// Expects parse_safetensors to refuse `bytes` with a BadInput naming the file and saying `what`.
void expect_refused(const std::string& bytes, const std::string& what) {
  try {
    parse_safetensors(bytes, kWhere);
    ADD_FAILURE() << "accepted a file that should fail with: " << what;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(kWhere + ":", 0), 0u) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << "message: " << msg << "\nexpected: " << what;
  }
}

TEST(SafeTensors, HalfPrecisionConversionsMatchHandComputedBits) {
  EXPECT_EQ(f16_to_float(0x3c00), 1.0f);
  EXPECT_EQ(f16_to_float(0xc000), -2.0f);
  EXPECT_EQ(f16_to_float(0x7bff), 65504.0f);                        // largest half
  EXPECT_EQ(f16_to_float(0x0001), std::ldexp(1.0f, -24));           // smallest subnormal
  EXPECT_EQ(f16_to_float(0x0400), std::ldexp(1.0f, -14));           // smallest normal
  EXPECT_EQ(f16_to_float(0x3555), 1.0f / 4 * (1 + 341.0f / 1024));  // 0.333251953125
  EXPECT_TRUE(std::isinf(f16_to_float(0x7c00)));
  EXPECT_TRUE(std::isnan(f16_to_float(0x7e00)));
  EXPECT_EQ(float_to_f16(1.0f), 0x3c00);
  EXPECT_EQ(float_to_f16(-2.0f), 0xc000);
  EXPECT_EQ(float_to_f16(1.0f + std::ldexp(1.0f, -11)), 0x3c00);      // tie: to even
  EXPECT_EQ(float_to_f16(1.0f + 3 * std::ldexp(1.0f, -11)), 0x3c02);  // tie: to even (up)
  EXPECT_EQ(float_to_f16(65519.0f), 0x7bff);
  EXPECT_EQ(float_to_f16(65520.0f), 0x7c00);                   // rounds to infinity
  EXPECT_EQ(float_to_f16(3 * std::ldexp(1.0f, -25)), 0x0002);  // subnormal tie 1.5 -> 2
  EXPECT_EQ(float_to_f16(std::ldexp(1.0f, -25)), 0x0000);      // subnormal tie 0.5 -> 0
  EXPECT_EQ(bf16_to_float(0x3f80), 1.0f);
  EXPECT_EQ(bf16_to_float(0x4049), 3.140625f);
  EXPECT_EQ(float_to_bf16(3.14159265f), 0x4049);
  EXPECT_EQ(float_to_bf16(1.0f + std::ldexp(1.0f, -8)), 0x3f80);  // tie: to even
  EXPECT_TRUE(std::isnan(bf16_to_float(float_to_bf16(std::nanf("")))));
}

TEST(SafeTensors, SerializedBytesFollowTheFormat) {
  SafeTensorsFile f;
  f.tensors["x"] = SafeTensor::from_float({1.0f, 2.0f}, {2});
  const std::string bytes = serialize_safetensors(f);
  const std::string header = R"({"x":{"data_offsets":[0,8],"dtype":"F32","shape":[2]}})";  // 54 chars
  const std::string padded = header + std::string(2, ' ');                                 // to 56
  EXPECT_EQ(bytes, make_file(padded, floats({1.0f, 2.0f})));
}

TEST(SafeTensors, RoundTripKeepsDtypesShapesBytesAndMetadata) {
  SafeTensorsFile f;
  f.tensors["f32"] = SafeTensor::from_float({1.5f, -2.0f, 3.25f, 0.0f, 5.0f, 6.0f}, {2, 3});
  f.tensors["f64"] = SafeTensor::from_double({0.1, 1e300}, {2});
  f.tensors["i64"] = SafeTensor::from_int64({-7, std::numeric_limits<int64_t>::max()}, {1, 2});
  f.tensors["i32"] = SafeTensor::from_int32({-1, 2, 3}, {3});
  f.tensors["scalar"] = SafeTensor::from_float({42.0f}, {});
  f.tensors["empty"] = SafeTensor::from_float({}, {0, 4});
  SafeTensor half;
  half.dtype = "F16";
  half.shape = {2};
  half.data = {0x00, 0x3c, 0x00, 0xc0};  // 1.0, -2.0
  f.tensors["f16"] = half;
  SafeTensor bf;
  bf.dtype = "BF16";
  bf.shape = {1};
  bf.data = {0x49, 0x40};  // 3.140625
  f.tensors["bf16"] = bf;
  f.metadata = {{"format", "pt"}, {"pcmdm", "{\"step\": 3}"}};

  const SafeTensorsFile g = parse_safetensors(serialize_safetensors(f), kWhere);
  EXPECT_EQ(g.metadata, f.metadata);
  ASSERT_EQ(g.tensors.size(), f.tensors.size());
  for (const auto& [name, t] : f.tensors) {
    const SafeTensor& u = g.at(name, kWhere);
    EXPECT_EQ(u.dtype, t.dtype) << name;
    EXPECT_EQ(u.shape, t.shape) << name;
    EXPECT_EQ(u.data, t.data) << name;
  }
  EXPECT_EQ(g.at("f16", kWhere).as_float(), (std::vector<float>{1.0f, -2.0f}));
  EXPECT_EQ(g.at("bf16", kWhere).as_float(), (std::vector<float>{3.140625f}));
  EXPECT_EQ(g.at("f64", kWhere).as_double(), (std::vector<double>{0.1, 1e300}));
  EXPECT_EQ(g.at("i32", kWhere).as_int64(), (std::vector<int64_t>{-1, 2, 3}));
  EXPECT_EQ(g.at("i32", kWhere).as_float(), (std::vector<float>{-1.0f, 2.0f, 3.0f}));
  EXPECT_EQ(g.at("scalar", kWhere).numel(), 1);
  EXPECT_EQ(g.at("empty", kWhere).numel(), 0);
}

TEST(SafeTensors, ParsesHandWrittenFileWithPaddingAndUnsortedOffsets) {
  // "b" is stored before "a" in the data; the header is padded with spaces, as writers do.
  const std::string header = R"({"__metadata__":{"format":"pt"},"a":{"dtype":"F32","shape":[1],"data_offsets":[8,12]},)"
                             R"("b":{"dtype":"I32","shape":[2],"data_offsets":[0,8]}}    )";
  std::string data(12, '\0');
  const int32_t b[2] = {7, -9};
  const float a = 0.5f;
  std::memcpy(data.data(), b, 8);
  std::memcpy(data.data() + 8, &a, 4);
  const SafeTensorsFile f = parse_safetensors(make_file(header, data), kWhere);
  EXPECT_EQ(f.metadata.at("format"), "pt");
  EXPECT_EQ(f.at("a", kWhere).as_float(), (std::vector<float>{0.5f}));
  EXPECT_EQ(f.at("b", kWhere).as_int64(), (std::vector<int64_t>{7, -9}));
}

TEST(SafeTensors, RefusesFilesTooShortOrWithBadHeaderLength) {
  expect_refused("abc", "too short");
  expect_refused(u64_le(0), "header length is 0");
  expect_refused(u64_le(100) + "{}", "exceeds the file size");
  expect_refused(u64_le(kSafeTensorsMaxHeaderBytes + 1) + "{}", "exceeds the limit");
}

TEST(SafeTensors, RefusesHeadersThatAreNotAnObjectOfValidEntries) {
  expect_refused(make_file("{not json", ""), "not valid JSON");
  expect_refused(make_file("[1, 2]", ""), "must be a JSON object");
  expect_refused(make_file(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[0,4]},)"
                           R"("a":{"dtype":"F32","shape":[1],"data_offsets":[4,8]}})",
                           floats({1, 2})),
                 "names tensor 'a' twice");
  expect_refused(make_file(R"({"a":{"dtype":"F32","shape":[1]}})", floats({1})),
                 "tensor 'a': header entry lacks \"data_offsets\"");
  expect_refused(make_file(R"({"a":{"dtype":"Q4","shape":[1],"data_offsets":[0,4]}})", floats({1})),
                 "unknown safetensors dtype 'Q4'");
  expect_refused(make_file(R"({"a":{"dtype":"F32","shape":[-1],"data_offsets":[0,4]}})", floats({1})),
                 "shape must be an array of non-negative integers");
  expect_refused(make_file(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[4,0]}})", floats({1})),
                 "end before they begin");
  expect_refused(make_file(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[0]}})", floats({1})), "two numbers");
  expect_refused(make_file(R"({"__metadata__":{"step":3}})", ""), "value 'step' is not a string");
  expect_refused(
      make_file(R"({"a":{"dtype":"F32","shape":[4611686018427387904, 4],"data_offsets":[0,4]}})", floats({1})),
      "is too large");
}

TEST(SafeTensors, RefusesByteRangesThatDoNotMatchTheShape) {
  expect_refused(make_file(R"({"a":{"dtype":"F32","shape":[2,2],"data_offsets":[0,12]}})", floats({1, 2, 3})),
                 "tensor 'a': data_offsets [0, 12] hold 12 bytes but shape [2, 2] of F32 needs 16");
}

TEST(SafeTensors, RefusesOverlapsHolesTruncationAndTrailingBytes) {
  expect_refused(make_file(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},)"
                           R"("b":{"dtype":"F32","shape":[2],"data_offsets":[4,12]}})",
                           floats({1, 2, 3})),
                 "tensors 'a' and 'b' overlap");
  expect_refused(make_file(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[4,8]}})", floats({1, 2})),
                 "a hole before 'a'");
  expect_refused(make_file(R"({"a":{"dtype":"F32","shape":[4],"data_offsets":[0,16]}})", floats({1, 2})), "truncated");
  expect_refused(make_file(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[0,4]}})", floats({1, 2})),
                 "4 bytes after the last tensor");
}

TEST(SafeTensors, WritesAtomicallyAndReadsSelectedTensorsFromDisk) {
  const std::string dir = testing::make_temp_dir("safetensors");
  const std::string path = dir + "/w.safetensors";
  SafeTensorsFile f;
  f.tensors["text_model.w"] = SafeTensor::from_float({1, 2, 3}, {3});
  f.tensors["vision_model.w"] = SafeTensor::from_float({4, 5}, {2});
  write_safetensors(path, f);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);  // no temporary left behind

  const SafeTensorsFile all = read_safetensors(path);
  EXPECT_EQ(all.tensors.size(), 2u);
  EXPECT_EQ(all.at("vision_model.w", path).as_float(), (std::vector<float>{4, 5}));
  const SafeTensorsFile text =
      read_safetensors(path, [](const std::string& n) { return n.rfind("text_model.", 0) == 0; });
  ASSERT_EQ(text.tensors.size(), 1u);
  EXPECT_EQ(text.at("text_model.w", path).as_float(), (std::vector<float>{1, 2, 3}));
  try {
    text.at("text_projection.weight", path);
    ADD_FAILURE() << "missing tensor accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": missing tensor 'text_projection.weight'");
  }

  // A file cut short is refused when read from disk too, naming the path.
  const std::string bytes = read_file(path);
  write_file_atomic(path, bytes.substr(0, bytes.size() - 4));
  try {
    read_safetensors(path);
    ADD_FAILURE() << "truncated file accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": tensor 'vision_model.w' ends at data byte"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_safetensors(dir + "/absent.safetensors"), Error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pcmdm
