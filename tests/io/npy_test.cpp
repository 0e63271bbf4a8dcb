#include "io/npy.h"

#include <gtest/gtest.h>
#include <zip.h>

#include <cmath>
#include <cstring>

#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

// A .npy file with the given header dict, written by hand (version 1.0 unless told).
std::string hand_made_npy(const std::string& dict, const std::string& data, int major = 1) {
  std::string header = dict;
  const size_t prefix = major == 1 ? 10 : 12;
  while ((prefix + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string out = "\x93NUMPY";
  out += char(major);
  out += char(0);
  const size_t n = header.size();
  out += char(n & 0xFF);
  out += char((n >> 8) & 0xFF);
  if (major != 1) {
    out += char((n >> 16) & 0xFF);
    out += char((n >> 24) & 0xFF);
  }
  return out + header + data;
}

std::string doubles(std::initializer_list<double> v) {
  std::string s(v.size() * 8, '\0');
  std::memcpy(s.data(), std::data(v), s.size());
  return s;
}

// Runs f, expects a BadInput error whose message contains every fragment.
template <typename F>
void expect_bad_input(F f, std::initializer_list<std::string> fragments) {
  try {
    f();
    ADD_FAILURE() << "no error thrown";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    for (const auto& frag : fragments)
      EXPECT_NE(std::string(e.what()).find(frag), std::string::npos) << e.what() << " lacks " << frag;
  }
}

TEST(Npy, LoadsEveryReferenceTestvectorWithItsShape) {
  PCMDM_REQUIRE_SHARED(dir, "testvectors");
  const std::pair<const char*, std::vector<int64_t>> files[] = {{"schedule_cosine_T1000.npy", {1000, 6}},
                                                                {"respaced_50.npy", {50}},
                                                                {"respaced_50_betas.npy", {50}},
                                                                {"respaced_ddim50.npy", {50}},
                                                                {"rot_aa.npy", {10, 3}},
                                                                {"rot_matrix.npy", {10, 3, 3}},
                                                                {"rot_6d.npy", {10, 6}},
                                                                {"rot_6d_back.npy", {10, 3, 3}},
                                                                {"amass90_poses_aa.npy", {90, 22, 3}},
                                                                {"amass90_trans.npy", {90, 3}},
                                                                {"amass90_features.npy", {90, 135}},
                                                                {"amass90_inverse_rots.npy", {90, 22, 3, 3}},
                                                                {"amass90_inverse_trans.npy", {90, 3}}};
  for (const auto& [name, shape] : files) {
    const NpyArray a = read_npy(dir + "/" + name);
    EXPECT_EQ(a.shape, shape) << name;
  }
  // Values quoted in testvectors/README.md.
  const auto sched = read_npy(dir + "/schedule_cosine_T1000.npy");
  EXPECT_EQ(sched.dtype, NpyDtype::Float64);
  EXPECT_EQ(sched.as_double()[0], 4.1284224821969140e-05);
  EXPECT_EQ(sched.as_double()[999 * 6 + 1], 2.4287669070348567e-09);
  const auto steps = read_npy(dir + "/respaced_50.npy");
  EXPECT_EQ(steps.dtype, NpyDtype::Int64);
  EXPECT_EQ(steps.as_int64()[1], 20);
  EXPECT_EQ(steps.as_int64()[49], 999);
  EXPECT_EQ(read_npy(dir + "/amass90_features.npy").as_double()[0], 0.7687159904390425);
}

TEST(Npy, ReserializingTestvectorsReproducesNumpyBytes) {
  PCMDM_REQUIRE_SHARED(dir, "testvectors");
  for (const char* name : {"rot_aa.npy", "respaced_50.npy", "amass90_inverse_rots.npy"}) {
    const std::string bytes = read_file(dir + "/" + name);
    EXPECT_EQ(serialize_npy(parse_npy(bytes, name)), bytes) << name;
  }
}

TEST(Npy, Float32HumanMl3dJointsLoad) {
  PCMDM_REQUIRE_SHARED(dir, "data/humanml3d_sample/new_joints_012314.npy");
  const NpyArray a = read_npy(dir);
  EXPECT_EQ(a.dtype, NpyDtype::Float32);
  EXPECT_EQ(a.shape, (std::vector<int64_t>{170, 22, 3}));
  EXPECT_EQ(a.as_float().size(), 170u * 22 * 3);
}

TEST(Npy, WriteReadRoundTripKeepsValuesAndDtype) {
  const std::string tmp = testing::make_temp_dir("npy");
  const NpyArray f64 = NpyArray::from_double({1.5, -2.25, M_PI, 1e-300, 0, 7}, {2, 3});
  const NpyArray f32 = NpyArray::from_float({0.1f, -3.5f}, {2});
  const NpyArray i64 = NpyArray::from_int64({-1, 1LL << 40, 3}, {3, 1});
  const NpyArray scalar = NpyArray::from_double({120.0}, {});
  for (const NpyArray* a : {&f64, &f32, &i64, &scalar}) {
    write_npy(tmp + "/a.npy", *a);
    const NpyArray b = read_npy(tmp + "/a.npy");
    EXPECT_EQ(b.dtype, a->dtype);
    EXPECT_EQ(b.shape, a->shape);
    EXPECT_EQ(b.data, a->data);
  }
  EXPECT_EQ(read_npy(tmp + "/a.npy").as_double(), std::vector<double>{120.0});
}

TEST(Npy, HeaderIsPaddedToSixtyFourBytesWithNumpyTupleSyntax) {
  const std::string one_d = serialize_npy(NpyArray::from_double({1, 2, 3, 4, 5}, {5}));
  // 10 prefix bytes + 57 dict characters + '\n' > 64, so the header fills 128 bytes.
  EXPECT_EQ(one_d.size(), 128u + 5 * 8);
  EXPECT_NE(one_d.find("'shape': (5,), }"), std::string::npos);
  EXPECT_EQ(one_d[127], '\n');
  EXPECT_EQ(one_d[126], ' ');
  const std::string scalar = serialize_npy(NpyArray::from_int64({9}, {}));
  EXPECT_NE(scalar.find("'descr': '<i8', 'fortran_order': False, 'shape': (), }"), std::string::npos);
}

TEST(Npy, ReadsVersion2And3Headers) {
  for (int major : {2, 3}) {
    const NpyArray a = parse_npy(
        hand_made_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }", doubles({4, 5}), major), "v.npy");
    EXPECT_EQ(a.as_double(), (std::vector<double>{4, 5}));
  }
}

TEST(Npy, ReadsBoolUint8AndInt32) {
  const NpyArray b = parse_npy(
      hand_made_npy("{'descr': '|b1', 'fortran_order': False, 'shape': (3,), }", std::string("\1\0\1", 3)), "b.npy");
  EXPECT_EQ(b.as_int64(), (std::vector<int64_t>{1, 0, 1}));
  const NpyArray u =
      parse_npy(hand_made_npy("{'descr': '|u1', 'fortran_order': False, 'shape': (2,), }", "\xff\x02"), "u.npy");
  EXPECT_EQ(u.as_double(), (std::vector<double>{255, 2}));
  const NpyArray i = parse_npy(
      hand_made_npy("{'shape': (1,), 'fortran_order': False, 'descr': '<i4'}", std::string("\xfe\xff\xff\xff", 4)),
      "i.npy");
  EXPECT_EQ(i.as_int64(), (std::vector<int64_t>{-2}));
}

TEST(Npy, ReadsUnicodeStringsAsUtf8) {
  std::string data(2 * 6 * 4, '\0');  // '<U6', shape (2,): "female", "é"
  const std::string word = "female";
  for (size_t k = 0; k < word.size(); ++k) data[4 * k] = word[k];
  data[24] = char(0xE9);
  const NpyArray a =
      parse_npy(hand_made_npy("{'descr': '<U6', 'fortran_order': False, 'shape': (2,), }", data), "s.npy");
  EXPECT_EQ(a.as_strings(), (std::vector<std::string>{"female", "\xC3\xA9"}));
  EXPECT_THROW(a.as_double(), Error);
}

TEST(Npy, RefusesFortranOrder) {
  expect_bad_input(
      [] {
        parse_npy(hand_made_npy("{'descr': '<f8', 'fortran_order': True, 'shape': (2,), }", doubles({1, 2})),
                  "fortran.npy");
      },
      {"fortran.npy", "Fortran"});
}

TEST(Npy, RefusesPickledObjectArrays) {
  expect_bad_input(
      [] {
        parse_npy(hand_made_npy("{'descr': '|O', 'fortran_order': False, 'shape': (1,), }", "\x80\x04"), "pickle.npy");
      },
      {"pickle.npy", "object"});
}

TEST(Npy, RefusesBigEndian) {
  expect_bad_input(
      [] {
        parse_npy(hand_made_npy("{'descr': '>f8', 'fortran_order': False, 'shape': (1,), }", doubles({1})), "be.npy");
      },
      {"be.npy", "big-endian"});
}

TEST(Npy, RefusesTruncatedData) {
  expect_bad_input(
      [] {
        parse_npy(hand_made_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (10,), }", doubles({1, 2, 3})),
                  "short.npy");
      },
      {"short.npy", "truncated", "80 bytes"});
}

TEST(Npy, RefusesShapeThatDisagreesWithByteCount) {
  expect_bad_input(
      [] {
        parse_npy(hand_made_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }", doubles({1, 2})),
                  "long.npy");
      },
      {"long.npy", "8 data bytes", "16"});
}

TEST(Npy, RefusesShapeWhoseProductOverflows) {
  expect_bad_input(
      [] {
        parse_npy(hand_made_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (4294967296, 4294967296, 4), }",
                                doubles({1})),
                  "huge.npy");
      },
      {"huge.npy", "overflow"});
  expect_bad_input(
      [] {
        parse_npy(
            hand_made_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2305843009213693952,), }", doubles({1})),
            "huge2.npy");
      },
      {"huge2.npy", "overflow"});
}

// Found by fuzz_npy (session 11): '<U0' items take no bytes, so an empty data section "held" a
// 1.8-billion-string shape and as_strings() allocated 57 GB.
TEST(Npy, RefusesZeroWidthStrings) {
  expect_bad_input(
      [] {
        parse_npy(hand_made_npy("{'descr': '<U0', 'fortran_order': False, 'shape': (1, 111, 10, 11311, 11, 13), }", ""),
                  "empty-strings.npy");
      },
      {"empty-strings.npy", "zero-width strings ('<U0')"});
}

TEST(Npy, RefusesHeaderOver64KiB) {
  std::string dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }" + std::string(70000, ' ');
  expect_bad_input([&] { parse_npy(hand_made_npy(dict, doubles({1}), 2), "bighead.npy"); }, {"bighead.npy", "64 KiB"});
}

TEST(Npy, RefusesNonNpyBytesAndBrokenHeaders) {
  expect_bad_input([] { parse_npy("PK\3\4 not numpy", "zip.npy"); }, {"zip.npy", "magic"});
  expect_bad_input([] { parse_npy(hand_made_npy("{'descr': '<f8', 'shape': (1,), }", doubles({1})), "k.npy"); },
                   {"k.npy", "fortran_order"});
  expect_bad_input(
      [] {
        parse_npy(hand_made_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (-1,), }", doubles({1})), "neg.npy");
      },
      {"neg.npy", "shape"});
  expect_bad_input(
      [] {
        parse_npy(hand_made_npy("{'descr': [('a', '<f8')], 'fortran_order': False, 'shape': (1,), }", doubles({1})),
                  "rec.npy");
      },
      {"rec.npy", "structured"});
  expect_bad_input(
      [] {
        parse_npy(hand_made_npy("{'descr': '<c16', 'fortran_order': False, 'shape': (1,), }", doubles({1, 2})),
                  "c.npy");
      },
      {"c.npy", "unsupported dtype"});
  const std::string good = hand_made_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }", doubles({1}));
  expect_bad_input([&] { parse_npy(good.substr(0, 40), "cut.npy"); }, {"cut.npy", "truncated"});
}

// Fuzz finding (fuzz_npy): a float array read as integers converted 7.1e28 to int64, which is
// undefined behaviour; now values that do not fit are BadInput.
TEST(Npy, FloatsThatDoNotFitAnIntegerAreRefusedAsIntegers) {
  const NpyArray a = NpyArray::from_double({7.12289e28, 2}, {2});
  expect_bad_input([&] { a.as_int64(); }, {"not representable as an integer"});
  expect_bad_input([] { NpyArray::from_double({std::nan("")}, {1}).as_int64(); }, {"not representable"});
  EXPECT_EQ(NpyArray::from_float({-3.0f, 1e18f}, {2}).as_int64(), (std::vector<int64_t>{-3, int64_t(1e18f)}));
}

TEST(Npy, ReadNpyNamesAMissingFile) {
  expect_bad_input([] { read_npy("/nonexistent/dir/x.npy"); }, {"/nonexistent/dir/x.npy"});
}

TEST(Npz, ReadsTheRealAmassArchive) {
  PCMDM_REQUIRE_SHARED(path, "data/amass_sample/amass_sample.npz");
  const auto arrays = read_npz(path);
  ASSERT_TRUE(arrays.count("poses") && arrays.count("trans") && arrays.count("mocap_framerate"));
  EXPECT_EQ(arrays.at("poses").shape, (std::vector<int64_t>{500, 156}));
  EXPECT_EQ(arrays.at("trans").shape, (std::vector<int64_t>{500, 3}));
  EXPECT_EQ(arrays.at("mocap_framerate").as_double(), std::vector<double>{120.0});
  EXPECT_EQ(arrays.at("gender").dtype, NpyDtype::Unicode);
  EXPECT_EQ(arrays.at("betas").shape, (std::vector<int64_t>{16}));
}

TEST(Npz, WriteReadRoundTrip) {
  const std::string tmp = testing::make_temp_dir("npz");
  std::map<std::string, NpyArray> arrays;
  arrays["poses"] = NpyArray::from_double({0.1, 0.2, 0.3, 0.4, 0.5, 0.6}, {2, 3});
  arrays["mocap_framerate"] = NpyArray::from_double({120.0}, {});
  arrays["ids"] = NpyArray::from_int64({5, 6}, {2});
  write_npz(tmp + "/a.npz", arrays);
  const auto back = read_npz(tmp + "/a.npz");
  ASSERT_EQ(back.size(), 3u);
  for (const auto& [name, a] : arrays) {
    EXPECT_EQ(back.at(name).shape, a.shape) << name;
    EXPECT_EQ(back.at(name).data, a.data) << name;
  }
  EXPECT_TRUE(parse_npz(serialize_npz({}), "empty.npz").empty());
}

TEST(Npz, RefusesNonZipBytes) {
  expect_bad_input([] { parse_npz("this is not a zip archive at all", "bad.npz"); }, {"bad.npz", "zip"});
  std::map<std::string, NpyArray> arrays{{"x", NpyArray::from_double({1, 2, 3}, {3})}};
  const std::string good = serialize_npz(arrays);
  expect_bad_input([&] { parse_npz(good.substr(0, good.size() / 2), "cut.npz"); }, {"cut.npz"});
}

TEST(Npz, RefusesCorruptMemberData) {
  std::map<std::string, NpyArray> arrays{{"x", NpyArray::from_double({1, 2, 3, 4, 5, 6, 7, 8}, {8})}};
  std::string bytes = serialize_npz(arrays);
  const size_t at = bytes.find(std::string("\x93NUMPY")) + 128 + 3;  // inside the data of x.npy
  bytes[at] ^= 0x5A;
  expect_bad_input([&] { parse_npz(bytes, "flipped.npz"); }, {"flipped.npz"});
}

// A zip holding one member written by hand, through libzip directly.
std::string zip_with_member(const std::string& name, const std::string& bytes) {
  zip_source_t* buffer = zip_source_buffer_create(nullptr, 0, 0, nullptr);
  zip_source_keep(buffer);
  zip_t* z = zip_open_from_source(buffer, ZIP_TRUNCATE, nullptr);
  zip_file_add(z, name.c_str(), zip_source_buffer(z, bytes.data(), bytes.size(), 0), 0);
  zip_close(z);
  zip_source_open(buffer);
  zip_source_seek(buffer, 0, SEEK_END);
  std::string out(size_t(zip_source_tell(buffer)), '\0');
  zip_source_seek(buffer, 0, SEEK_SET);
  zip_source_read(buffer, out.data(), out.size());
  zip_source_close(buffer);
  zip_source_free(buffer);
  return out;
}

TEST(Npz, MemberErrorsNameTheArchiveAndMember) {
  const std::string fortran = hand_made_npy("{'descr': '<f8', 'fortran_order': True, 'shape': (1,), }", doubles({1}));
  expect_bad_input([&] { parse_npz(zip_with_member("poses.npy", fortran), "arch.npz"); },
                   {"arch.npz:poses.npy", "Fortran"});
}

TEST(Npz, ReadsDeflatedMembersAndSkipsNonArrays) {
  const std::string npy = serialize_npy(NpyArray::from_double(std::vector<double>(1000, 0.5), {1000}));
  const auto arrays = parse_npz(zip_with_member("x.npy", npy), "deflated.npz");  // libzip deflates by default
  ASSERT_EQ(arrays.count("x"), 1u);
  EXPECT_EQ(arrays.at("x").as_double()[999], 0.5);
  EXPECT_TRUE(parse_npz(zip_with_member("readme.txt", "hello"), "txt.npz").empty());
}

// Size limits: a member whose directory entry claims 3 GiB from a few hundred compressed bytes is
// refused before anything is allocated for it (deflate cannot expand more than ~1032:1).
TEST(Npz, MemberClaimingFarMoreThanItsCompressedBytesIsRefused) {
  const std::string npy = serialize_npy(NpyArray::from_double(std::vector<double>(1000, 0.5), {1000}));
  std::string bytes = zip_with_member("x.npy", npy);
  auto put_u32 = [&](size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes[at + i] = char((v >> (8 * i)) & 0xff);
  };
  const uint32_t claimed = 3u << 30;
  put_u32(bytes.find("PK\3\4") + 22, claimed);  // local header: uncompressed size
  put_u32(bytes.find("PK\1\2") + 24, claimed);  // central directory: uncompressed size
  expect_bad_input([&] { parse_npz(bytes, "bomb.npz"); }, {"bomb.npz:x.npy", "impossible"});
}

}  // namespace
}  // namespace pcmdm
