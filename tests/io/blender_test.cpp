// Blender (3.4, Debian's package) imports a BVH written by the project: same bones, frame range,
// frame rate, and the same joint positions as our forward kinematics.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "io/bvh.h"
#include "test_support.h"
#include "util/atomic_file.h"

namespace pcmdm {
namespace {

TEST(Blender, ImportsBandaiClipWrittenByProject) {
  if (!testing::blender_on_path()) GTEST_SKIP() << "blender is not on PATH (apt-get install blender)";
  const std::string shared = testing::shared_dir();
  const std::string src = shared + "/data/bandai/ds2/data/dataset-2_wave-left-hand_elderly_001.bvh";
  if (shared.empty() || !file_exists(src)) GTEST_SKIP() << "Bandai data not found under ../shared/data/bandai";

  const BvhClip clip = read_bvh(src);
  const std::string dir = testing::make_temp_dir("blender");
  const std::string bvh = dir + "/written.bvh";
  write_bvh(bvh, clip.skeleton, clip.motion);
  const testing::BlenderImport imported = testing::blender_import_bvh(bvh, dir);
  const int bones = imported.bones, first = imported.scene_first, last = imported.scene_last;
  const int action_first = imported.action_first, action_last = imported.action_last;
  const double fps = imported.fps;
  const auto& heads = imported.heads;
  const std::string& out = imported.output;
  ASSERT_EQ(bones, clip.skeleton.n_joints()) << out;
  EXPECT_EQ(bones, 21);
  // The animation covers exactly the clip; Blender 3.4 sets the scene's end one frame past it.
  EXPECT_EQ(action_first, 1);
  EXPECT_EQ(action_last - action_first + 1, clip.motion.n_frames);
  EXPECT_EQ(first, 1);
  EXPECT_GE(last, action_last);
  EXPECT_NEAR(fps, 30.0, 1e-6);

  // Blender stands BVH's Y-up world in its Z-up one: (x, y, z) -> (x, -z, y), in file units.
  const std::vector<Vec3> p = forward_kinematics(clip.skeleton, clip.motion);
  const int J = clip.skeleton.n_joints();
  for (auto [frame, t] : {std::pair{action_first, 0}, std::pair{action_last, clip.motion.n_frames - 1}}) {
    for (int j = 0; j < J; ++j) {
      auto it = heads.find({frame, clip.skeleton.names[j]});
      ASSERT_NE(it, heads.end()) << clip.skeleton.names[j];
      const Vec3& q = p[size_t(t) * J + j];
      EXPECT_NEAR(it->second[0], q[0], 1e-3) << clip.skeleton.names[j] << " frame " << t;
      EXPECT_NEAR(it->second[1], -q[2], 1e-3) << clip.skeleton.names[j] << " frame " << t;
      EXPECT_NEAR(it->second[2], q[1], 1e-3) << clip.skeleton.names[j] << " frame " << t;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pcmdm
