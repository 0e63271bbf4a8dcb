// The export unit on its own: one decode, and every format written from it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "export/decoded_motion.h"
#include "export/motion_files.h"
#include "io/bvh.h"
#include "io/gltf.h"
#include "io/npy.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

// A Z-up three-joint chain (as SMPL data is), walking along +X and turning.
Skeleton z_up_skeleton() {
  Skeleton s;
  s.names = {"Pelvis", "Spine", "Head"};
  s.parents = {-1, 0, 1};
  s.offsets = {{0, 0, 0}, {0, 0, 0.3}, {0, 0, 0.25}};
  s.end_sites = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0.1}};
  s.has_end_site = {false, false, true};
  s.up_axis = 2;
  s.metres_per_unit = 1.0;
  return s;
}

Motion walking(int frames) {
  Motion m;
  m.fps = 30;
  m.resize(frames, 3);
  for (int t = 0; t < frames; ++t) {
    m.rotation(t, 0) = axis_angle_to_matrix({0, 0, 0.02 * t});
    m.rotation(t, 1) = axis_angle_to_matrix({0.1 * std::sin(0.3 * t), 0, 0});
    m.rotation(t, 2) = axis_angle_to_matrix({0, 0.05 * t, 0});
    m.root_positions[t] = {0.04 * t, 0.01 * t, 0.9 + 0.02 * std::sin(0.5 * t)};
  }
  return m;
}

DecodedMotion decoded(int frames) {
  const Skeleton s = z_up_skeleton();
  return decode_features(s, motion_to_features(s, walking(frames), FeatureOptions{}), 30.0);
}

TEST(DecodedMotion, IsYUpInMetresAndKeepsTheFeatures) {
  const DecodedMotion d = decoded(20);
  EXPECT_EQ(d.skeleton.up_axis, 1);
  EXPECT_EQ(d.motion.n_frames, 20);
  EXPECT_EQ(d.features.n_frames, 20);
  ASSERT_EQ(d.joints.size(), size_t(20 * 3 * 3));
  // Standing: the head is above the pelvis along +Y after the Z-up -> Y-up turn.
  for (int t = 0; t < 20; ++t) EXPECT_GT(d.joints[(t * 3 + 2) * 3 + 1], d.joints[(t * 3 + 0) * 3 + 1] + 0.4);
}

TEST(MotionFiles, EveryFormatIsWrittenAndReadsBack) {
  const DecodedMotion d = decoded(15);
  const std::string dir = testing::make_temp_dir("motion_files");
  write_motion_files(dir + "/out", d);
  for (const MotionFormat& f : motion_formats()) {
    ASSERT_TRUE(file_exists(dir + "/out/" + f.file)) << f.file;
    EXPECT_EQ(read_file(dir + "/out/" + f.file), f.format(d)) << f.file;
  }
  const NpyArray joints = read_npy(dir + "/out/joints.npy");
  EXPECT_EQ(joints.shape, (std::vector<int64_t>{15, 3, 3}));
  EXPECT_EQ(joints.as_float(), d.joints);
  EXPECT_EQ(read_npy(dir + "/out/features.npy").shape, (std::vector<int64_t>{15, d.features.dim}));
  EXPECT_EQ(read_bvh(dir + "/out/motion.bvh").motion.n_frames, 15);
  const GlbContents glb = parse_glb(read_file(dir + "/out/motion.glb"), "motion.glb");
  EXPECT_EQ(glb.names, d.skeleton.names);
  EXPECT_EQ(glb.n_frames(), 15);
  std::filesystem::remove_all(dir);
}

TEST(MotionFiles, FormatsAreFoundByNameAndUnknownOnesNamed) {
  EXPECT_EQ(motion_format("glb", "format").file, "motion.glb");
  EXPECT_EQ(motion_format("bvh", "format").content_type, "text/plain");
  try {
    motion_format("fbx", "field \"format\"");
    FAIL() << "fbx was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected joints, features, bvh, glb"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pcmdm
