#include "test_support.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pcmdm::testing {

std::string shared_dir() {
  if (const char* env = std::getenv("PCMDM_SHARED")) return env;
  std::filesystem::path p = std::filesystem::path(PCMDM_SOURCE_DIR).parent_path() / "shared";
  std::error_code ec;
  if (std::filesystem::exists(p / "DESIGN.md", ec)) return p.string();
  return "";
}

std::string make_temp_dir(const std::string& tag) {
  std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("pcmdm-test-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(p);
  return p.string();
}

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
)PY";

// glTF: the scene's fps is set first (the importer places key i at time * fps); the armature's
// bone count, the action's range and the bone heads (Blender's Z-up, metres) at its first and last frame.
// Debian 12's numpy dropped np.bool, which the importer still uses: put it back.
const char* kGltfScript = R"PY(
import sys
import numpy
numpy.bool = bool
import bpy
args = sys.argv[sys.argv.index('--') + 1:]
path, fps = args[0], float(args[1])
scene = bpy.context.scene
scene.render.fps = round(fps)
scene.render.fps_base = round(fps) / fps
bpy.ops.import_scene.gltf(filepath=path)
arms = [o for o in scene.objects if o.type == 'ARMATURE']
print('PCMDM armatures %d' % len(arms))
arm = arms[0]
)PY";

// What both importers' scripts end with: the imported armature `arm` in `scene`, reported as the
// "PCMDM ..." lines parse_blender_output reads.
const char* kReportScript = R"PY(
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

// The "PCMDM ..." lines the scripts print.
BlenderImport parse_blender_output(std::string output) {
  BlenderImport r;
  r.output = std::move(output);
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream in(line);
    std::string tag, what;
    if (!(in >> tag >> what) || tag != "PCMDM") continue;
    if (what == "bones") in >> r.bones;
    if (what == "frames") in >> r.scene_first >> r.scene_last;
    if (what == "action") in >> r.action_first >> r.action_last;
    if (what == "fps") in >> r.fps;
    if (what == "head") {
      int frame;
      std::string name;
      std::array<double, 3> p;
      in >> frame >> name >> p[0] >> p[1] >> p[2];
      r.heads[{frame, name}] = p;
    }
  }
  return r;
}

}  // namespace

std::string run_command(const std::string& command) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  ::pclose(p);
  return out;
}

bool blender_on_path() { return std::system("command -v blender > /dev/null 2>&1") == 0; }

BlenderImport blender_import_bvh(const std::string& bvh_path, const std::string& work_dir) {
  const std::string script = work_dir + "/import.py";
  std::ofstream(script) << kScript << kReportScript;
  return parse_blender_output(
      run_command("timeout 300 blender -b --factory-startup --python '" + script + "' -- '" + bvh_path + "' 2>&1"));
}

BlenderImport blender_import_gltf(const std::string& glb_path, double fps, const std::string& work_dir) {
  const std::string script = work_dir + "/import_gltf.py";
  std::ofstream(script) << kGltfScript << kReportScript;
  return parse_blender_output(run_command("timeout 300 blender -b --factory-startup --python '" + script + "' -- '" +
                                          glb_path + "' " + std::to_string(fps) + " 2>&1"));
}

}  // namespace pcmdm::testing
