// Issue 4's end-to-end check: the real `pcmdm generate` on the shipped Bandai model writes every
// output for a 3-prompt stream, and Blender imports its motion.bvh and motion.glb with the model's
// joint count, the stream's frame count and frame rate; the Khronos validator passes the .glb.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "io/bvh.h"
#include "io/gltf.h"
#include "io/npy.h"
#include "test_support.h"
#include "util/atomic_file.h"

namespace pcmdm {
namespace {

TEST(GenerateExport, ThreePromptStreamWritesEveryOutputAndBlenderImportsTheBvh) {
  const std::string model = std::string(PCMDM_SOURCE_DIR) + "/models/default";
  if (!std::filesystem::exists(model + "/model.json")) GTEST_SKIP() << "no shipped model in " << model;
  const std::string out = testing::make_temp_dir("generate_export");
  const std::string command = std::string(PCMDM_BINARY_DIR) + "/pcmdm generate --model '" + model +
                              "' --prompt 'walk happily:2' --prompt 'wave right hand:1.5' --prompt 'bow:2' "
                              "--sampler compositional --steps 10 --seed 3 --quiet --out '" +
                              out + "' 2>&1; echo rc=$?";
  const std::string printed = testing::run_command(command);
  ASSERT_NE(printed.find("rc=0"), std::string::npos) << printed;
  for (const char* file : {"joints.npy", "features.npy", "segments.json", "motion.bvh", "motion.glb"})
    ASSERT_TRUE(std::filesystem::exists(out + "/" + file)) << file << "\n" << printed;

  const nlohmann::json segments = nlohmann::json::parse(read_file(out + "/segments.json"));
  ASSERT_EQ(segments["segments"].size(), 3u);
  const int frames = 60 + 45 + 60;  // 30 fps
  const NpyArray joints = read_npy(out + "/joints.npy");
  ASSERT_EQ(joints.shape.size(), 3u);
  EXPECT_EQ(joints.shape[0], frames);
  EXPECT_EQ(joints.shape[2], 3);
  const BvhClip clip = read_bvh(out + "/motion.bvh");
  EXPECT_EQ(clip.motion.n_frames, frames);
  EXPECT_EQ(clip.skeleton.n_joints(), int(joints.shape[1]));
  const GlbContents glb = parse_glb(read_file(out + "/motion.glb"), "motion.glb");
  EXPECT_EQ(glb.n_frames(), frames);
  EXPECT_EQ(glb.names, clip.skeleton.names);
  EXPECT_NEAR(glb.times.back(), (frames - 1) / 30.0, 1e-6);

  const std::string validator = std::string(PCMDM_SOURCE_DIR) + "/tests/io/validate_gltf.mjs";
  if (file_exists(std::string(PCMDM_SOURCE_DIR) + "/web/node_modules/gltf-validator/package.json")) {
    const std::string report = testing::run_command("node '" + validator + "' '" + out + "/motion.glb' 2>&1");
    EXPECT_NE(report.find("\"numErrors\":0"), std::string::npos) << report;
  } else {
    std::cout << "[ note     ] gltf-validator is not installed (cd web && npm ci): motion.glb not validated\n";
  }

  if (!testing::blender_on_path()) GTEST_SKIP() << "blender is not on PATH (apt-get install blender)";
  const testing::BlenderImport imported = testing::blender_import_bvh(out + "/motion.bvh", out);
  EXPECT_EQ(imported.bones, int(joints.shape[1])) << imported.output;
  EXPECT_EQ(imported.action_last - imported.action_first + 1, frames) << imported.output;
  EXPECT_NEAR(imported.fps, 30.0, 1e-6) << imported.output;
  const testing::BlenderImport gltf = testing::blender_import_gltf(out + "/motion.glb", 30.0, out);
  EXPECT_EQ(gltf.bones, int(joints.shape[1])) << gltf.output;
  EXPECT_EQ(gltf.action_last - gltf.action_first + 1, frames) << gltf.output;
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace pcmdm
