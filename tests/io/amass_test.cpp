#include "io/amass.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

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

std::map<std::string, NpyArray> small_amass(int frames, int pose_values) {
  std::vector<double> poses(size_t(frames) * pose_values), trans(size_t(frames) * 3);
  for (size_t i = 0; i < poses.size(); ++i) poses[i] = 0.001 * double(i % 97);
  for (size_t i = 0; i < trans.size(); ++i) trans[i] = 0.01 * double(i);
  return {{"poses", NpyArray::from_double(poses, {frames, pose_values})},
          {"trans", NpyArray::from_double(trans, {frames, 3})},
          {"mocap_framerate", NpyArray::from_double({60.0}, {})}};
}

TEST(Amass, SampleAt30FpsIsEveryFourthFrameOfTheTestvectors) {
  PCMDM_REQUIRE_SHARED(dir, "");
  const AmassMotion a = read_amass(dir + "/data/amass_sample/amass_sample.npz");
  EXPECT_EQ(a.source_fps, 120.0);
  EXPECT_EQ(a.motion.fps, 30.0);
  EXPECT_EQ(a.motion.n_frames, 125);  // source frames 0, 4, ..., 496
  EXPECT_EQ(a.motion.n_joints, 22);
  EXPECT_EQ(a.skeleton.n_joints(), 22);
  const auto aa = read_npy(dir + "/testvectors/amass90_poses_aa.npy").as_double();
  const auto trans = read_npy(dir + "/testvectors/amass90_trans.npy").as_double();
  for (int t = 0; t < 90; ++t) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.motion.root_positions[t][k], trans[3 * t + k]);
    for (int j = 0; j < 22; ++j) {
      const size_t k = 3 * (size_t(t) * 22 + j);
      EXPECT_EQ(a.motion.rotation(t, j), axis_angle_to_matrix({aa[k], aa[k + 1], aa[k + 2]}));
    }
  }
}

TEST(Amass, KeepsSourceRateWhenAsked) {
  PCMDM_REQUIRE_SHARED(path, "data/amass_sample/amass_sample.npz");
  const AmassMotion a = read_amass(path, 0);
  EXPECT_EQ(a.motion.n_frames, 500);
  EXPECT_EQ(a.motion.fps, 120.0);
}

TEST(Amass, AcceptsBody66ValuesAndTheOtherFrameRateKey) {
  auto arrays = small_amass(4, 66);
  arrays["mocap_frame_rate"] = arrays["mocap_framerate"];
  arrays.erase("mocap_framerate");
  const AmassMotion a = parse_amass(arrays, "small.npz", 0);
  EXPECT_EQ(a.source_fps, 60.0);
  EXPECT_EQ(a.motion.n_frames, 4);
  auto value = [](int i) { return 0.001 * double(i % 97); };  // as small_amass fills them
  const int k = 2 * 66 + 3 * 21;                              // frame 2, joint 21
  EXPECT_EQ(a.motion.rotation(2, 21), axis_angle_to_matrix({value(k), value(k + 1), value(k + 2)}));
  EXPECT_EQ(a.motion.root_positions[3][1], 0.01 * 10);
}

TEST(Amass, RefusesMissingArrays) {
  const std::string tmp = testing::make_temp_dir("amass");
  for (const char* key : {"poses", "trans", "mocap_framerate"}) {
    auto arrays = small_amass(3, 156);
    arrays.erase(key);
    write_npz(tmp + "/m.npz", arrays);
    expect_bad_input([&] { read_amass(tmp + "/m.npz"); }, {tmp + "/m.npz", "missing array", key});
  }
}

TEST(Amass, RefusesWrongShapes) {
  expect_bad_input([] { parse_amass(small_amass(3, 60), "short.npz"); }, {"short.npz", "'poses'", "(3, 60)"});
  auto arrays = small_amass(3, 156);
  arrays["trans"] = NpyArray::from_double(std::vector<double>(6, 0.0), {2, 3});
  expect_bad_input([&] { parse_amass(arrays, "t.npz"); }, {"t.npz", "'trans'", "(2, 3)", "expected (3, 3)"});
  arrays = small_amass(3, 156);
  arrays["mocap_framerate"] = NpyArray::from_double({-1.0}, {});
  expect_bad_input([&] { parse_amass(arrays, "fps.npz"); }, {"fps.npz", "mocap_framerate"});
  arrays = small_amass(3, 156);
  arrays["poses"] = NpyArray::from_int64(std::vector<int64_t>(3 * 156, 0), {3, 156});
  expect_bad_input([&] { parse_amass(arrays, "int.npz"); }, {"int.npz", "floating-point"});
}

TEST(Amass, RefusesNonNumbers) {
  auto arrays = small_amass(2, 66);
  std::vector<double> t(6, 0.0);
  t[4] = std::nan("");
  arrays["trans"] = NpyArray::from_double(t, {2, 3});
  expect_bad_input([&] { parse_amass(arrays, "nan.npz"); }, {"nan.npz", "NaN"});
}

TEST(Amass, RefusesFilesThatAreNotNpz) {
  const std::string tmp = testing::make_temp_dir("amass-bad");
  write_file_atomic(tmp + "/walk.npz", "BVH is not an npz\n");
  expect_bad_input([&] { read_amass(tmp + "/walk.npz"); }, {tmp + "/walk.npz", "zip"});
  expect_bad_input([&] { read_amass(tmp + "/absent.npz"); }, {tmp + "/absent.npz"});
}

}  // namespace
}  // namespace pcmdm
