#pragma once
// Helpers shared by the tests: where ../shared is, and temp folders.
#include <array>
#include <map>
#include <string>
#include <utility>

namespace pcmdm::testing {
// Path of ../shared (or $PCMDM_SHARED), or "" when absent; tests that need it GTEST_SKIP() with
// a message naming what is missing.
std::string shared_dir();
std::string make_temp_dir(const std::string& tag);

// Runs a shell command; returns what it printed (stdout; add 2>&1 for stderr too).
std::string run_command(const std::string& command);

// Blender (Debian's 3.4) importing a BVH or glTF headlessly, as users do.
bool blender_on_path();
struct BlenderImport {
  int bones = -1, scene_first = -1, scene_last = -1, action_first = -1, action_last = -1;
  double fps = -1;
  // World-space bone heads (Blender's Z-up, file units) at the action's first and last frame.
  std::map<std::pair<int, std::string>, std::array<double, 3>> heads;
  std::string output;  // everything Blender printed, for failure messages
};
BlenderImport blender_import_bvh(const std::string& bvh_path, const std::string& work_dir);
// Blender's glTF importer on a .glb, the scene set to `fps` first; heads are in metres.
BlenderImport blender_import_gltf(const std::string& glb_path, double fps, const std::string& work_dir);
}  // namespace pcmdm::testing

#define PCMDM_REQUIRE_SHARED(path_var, rel)                                       \
  std::string path_var = ::pcmdm::testing::shared_dir();                          \
  if (path_var.empty()) GTEST_SKIP() << "../shared not found (set PCMDM_SHARED)"; \
  path_var += "/" rel
