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

// Debian 12's importer opens files with mode 'rU', which Python 3.11 rejects: drop the 'U'.
const char* kScript = R"PY(
import builtins, sys
_open = builtins.open
def _open_without_u(file, mode='r', *args, **kwargs):
    if isinstance(mode, str):
        mode = mode.replace('U', '')
    return _open(file, mode, *args, **kwargs)
builtins.open = _open_without_u

import bpy
path = sys.argv[sys.argv.index('--') + 1]
bpy.context.scene.frame_start = 1
bpy.context.scene.frame_end = 1  # the importer only ever extends the scene's range
bpy.ops.import_anim.bvh(filepath=path, update_scene_fps=True, update_scene_duration=True)
arm = [o for o in bpy.context.scene.objects if o.type == 'ARMATURE'][0]
scene = bpy.context.scene
print('PCMDM bones %d' % len(arm.data.bones))
print('PCMDM frames %d %d' % (scene.frame_start, scene.frame_end))
action = arm.animation_data.action
print('PCMDM action %d %d' % (round(action.frame_range[0]), round(action.frame_range[1])))
print('PCMDM fps %.6f' % (scene.render.fps / scene.render.fps_base))
for frame in (round(action.frame_range[0]), round(action.frame_range[1])):
    scene.frame_set(frame)
    for bone in arm.pose.bones:
        h = arm.matrix_world @ bone.head
        print('PCMDM head %d %s %.6f %.6f %.6f' % (frame, bone.name, h.x, h.y, h.z))
)PY";

bool blender_on_path() { return std::system("command -v blender > /dev/null 2>&1") == 0; }

std::string run(const std::string& command) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  ::pclose(p);
  return out;
}

TEST(Blender, ImportsBandaiClipWrittenByProject) {
  if (!blender_on_path()) GTEST_SKIP() << "blender is not on PATH (apt-get install blender)";
  const std::string shared = testing::shared_dir();
  const std::string src = shared + "/data/bandai/ds2/data/dataset-2_wave-left-hand_elderly_001.bvh";
  if (shared.empty() || !file_exists(src)) GTEST_SKIP() << "Bandai data not found under ../shared/data/bandai";

  const BvhClip clip = read_bvh(src);
  const std::string dir = testing::make_temp_dir("blender");
  const std::string bvh = dir + "/written.bvh", script = dir + "/import.py";
  write_bvh(bvh, clip.skeleton, clip.motion);
  write_file_atomic(script, kScript);
  const std::string out = run("timeout 300 blender -b --factory-startup --python '" + script + "' -- '" + bvh + "' 2>&1");

  int bones = -1, first = -1, last = -1, action_first = -1, action_last = -1;
  double fps = -1;
  std::map<std::pair<int, std::string>, Vec3> heads;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream in(line);
    std::string tag, what;
    if (!(in >> tag >> what) || tag != "PCMDM") continue;
    if (what == "bones") in >> bones;
    if (what == "frames") in >> first >> last;
    if (what == "action") in >> action_first >> action_last;
    if (what == "fps") in >> fps;
    if (what == "head") {
      int frame;
      std::string name;
      Vec3 h;
      in >> frame >> name >> h[0] >> h[1] >> h[2];
      heads[{frame, name}] = h;
    }
  }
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
