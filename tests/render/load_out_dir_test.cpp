// Reading an OUT_DIR or a bare joints.npy back for rendering, with clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "io/npy.h"
#include "render/render.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm::render {
namespace {

std::string error_of(const std::string& path) {
  try {
    load_render_input(path);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    return e.what();
  }
  return "";
}

TEST(LoadOutDir, ReadsJointsAndSegmentsJson) {
  const std::string dir = pcmdm::testing::make_temp_dir("render-load");
  write_npy(dir + "/joints.npy", NpyArray::from_float(std::vector<float>(4 * 21 * 3, 0.5f), {4, 21, 3}));
  write_file_atomic(dir + "/segments.json",
                    R"({"fps": 30, "segments": [{"text": "wave", "first_frame": 0, "n_frames": 4}]})");
  RenderInput in = load_render_input(dir);
  EXPECT_EQ(in.n_frames, 4);
  EXPECT_EQ(in.n_joints, 21);
  ASSERT_EQ(in.segments.size(), 1u);
  EXPECT_EQ(in.segments[0].text, "wave");
  EXPECT_EQ(default_output_dir(dir), dir);
  EXPECT_EQ(default_output_dir(dir + "/joints.npy"), dir);
  EXPECT_EQ(load_render_input(dir + "/joints.npy").segments.size(), 1u);  // segments.json beside it
}

TEST(LoadOutDir, MissingFilesWrongShapesAndNansAreClearErrors) {
  const std::string dir = pcmdm::testing::make_temp_dir("render-load-bad");
  EXPECT_EQ(error_of(dir + "/nothing"), dir + "/nothing: no such file or directory");
  std::filesystem::create_directories(dir + "/empty");
  EXPECT_NE(error_of(dir + "/empty").find("no joints.npy in this folder"), std::string::npos);
  write_npy(dir + "/flat.npy", NpyArray::from_float(std::vector<float>(6, 0.f), {2, 3}));
  EXPECT_EQ(error_of(dir + "/flat.npy"),
            dir + "/flat.npy: expected joint positions of shape (frames, joints, 3), found (2, 3)");
  std::vector<float> v(2 * 22 * 3, 0.f);
  v[22 * 3 + 5] = std::nanf("");
  write_npy(dir + "/nan.npy", NpyArray::from_float(v, {2, 22, 3}));
  EXPECT_EQ(error_of(dir + "/nan.npy"),
            dir + "/nan.npy: joint position is not finite (NaN or inf) at frame 1, joint 1");
}

}  // namespace
}  // namespace pcmdm::render
