// Real motions through the whole path: joints.npy + segments.json on disk -> motion.png / .gif.
// PCMDM_RENDER_EXAMPLE_DIR=DIR keeps the Bandai OUT_DIR there (docs/RENDER.md renders it).
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>

#include "io/bvh.h"
#include "io/npy.h"
#include "render/render.h"
#include "render/scene.h"
#include "test_support.h"
#include "util/atomic_file.h"

namespace pcmdm::render {
namespace {

Image read_png_file(const std::string& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  EXPECT_TRUE(png_image_begin_read_from_file(&image, path.c_str())) << path;
  image.format = PNG_FORMAT_RGB;
  Image img(int(image.width), int(image.height));
  EXPECT_TRUE(png_image_finish_read(&image, nullptr, img.rgb.data(), 0, nullptr));
  return img;
}

int pixels_near(const Image& img, const Color& c) {
  int n = 0;
  for (size_t i = 0; i < img.rgb.size(); i += 3)
    n += std::abs(img.rgb[i] - c.r) + std::abs(img.rgb[i + 1] - c.g) + std::abs(img.rgb[i + 2] - c.b) < 8;
  return n;
}

RenderOptions small_options() {
  RenderOptions o;
  o.image_width = 500;
  o.gif_size = 128;
  o.gif_frame_step = 3;
  o.write_mp4 = false;
  return o;
}

TEST(RealMotion, HumanMl3dClipWithoutParentsUsesTheSmplSkeleton) {
  PCMDM_REQUIRE_SHARED(npy, "data/humanml3d_sample/new_joints_012314.npy");
  if (!file_exists(npy)) GTEST_SKIP() << npy << " not found";
  const std::string dir = pcmdm::testing::make_temp_dir("render-hml");
  write_file_atomic(dir + "/joints.npy", read_file(npy));
  write_file_atomic(dir + "/segments.json", R"({"fps": 20, "segments": [
      {"text": "first half of clip 012314", "first_frame": 0, "n_frames": 90},
      {"text": "second half of clip 012314", "first_frame": 90, "n_frames": 80}]})");
  RenderInput in = load_render_input(dir);
  EXPECT_EQ(in.n_frames, 170);
  EXPECT_TRUE(in.parents.empty());  // drawn with known_parents(22)
  RenderReport r = render_generation_outputs(dir, small_options());
  ASSERT_EQ(r.written.size(), 2u);
  Image png = read_png_file(dir + "/motion.png");
  EXPECT_EQ(png.width, 500);
  EXPECT_GT(pixels_near(png, segment_color(0)), 300);
  EXPECT_GT(pixels_near(png, segment_color(1)), 300);
}

TEST(RealMotion, BandaiWalkRunBowStreamRendersEverySegment) {
  PCMDM_REQUIRE_SHARED(data, "data/bandai/ds1/data");
  const char* keep = std::getenv("PCMDM_RENDER_EXAMPLE_DIR");
  const std::string dir = keep && *keep ? keep : pcmdm::testing::make_temp_dir("render-bandai");
  make_directories(dir);
  const std::vector<std::pair<std::string, std::string>> clips = {{"dataset-1_walk_normal_001", "walk forward"},
                                                                  {"dataset-1_run_active_001", "run, active"},
                                                                  {"dataset-1_bow_active_001", "bow, active"}};
  std::vector<float> joints;
  nlohmann::json segs = nlohmann::json::array();
  int frames = 0, n_joints = 0;
  std::vector<int> parents;
  double end_x = 0, end_z = 0;  // each clip continues where the previous one stopped
  for (const auto& [stem, text] : clips) {
    const std::string path = data + "/" + stem + ".bvh";
    if (!file_exists(path)) GTEST_SKIP() << path << " not found";
    BvhClip c = read_bvh(path);
    std::vector<Vec3> pos = forward_kinematics(c.skeleton, c.motion);
    const double m = c.skeleton.metres_per_unit;
    n_joints = c.skeleton.n_joints(), parents = c.skeleton.parents;
    const double ox = end_x - pos[0][0] * m, oz = end_z - pos[0][2] * m;
    for (const Vec3& p : pos) {
      joints.push_back(float(p[0] * m + ox)), joints.push_back(float(p[1] * m)), joints.push_back(float(p[2] * m + oz));
    }
    const Vec3& last_root = pos[size_t(c.motion.n_frames - 1) * n_joints];
    end_x = last_root[0] * m + ox, end_z = last_root[2] * m + oz;
    segs.push_back({{"text", text}, {"first_frame", frames}, {"n_frames", c.motion.n_frames}});
    frames += c.motion.n_frames;
  }
  ASSERT_EQ(n_joints, 21);
  write_npy(dir + "/joints.npy", NpyArray::from_float(joints, {frames, n_joints, 3}));
  nlohmann::json j = {{"fps", 30}, {"segments", segs}, {"parents", parents}};
  write_file_atomic(dir + "/segments.json", j.dump(2));

  RenderReport r = render_generation_outputs(dir, small_options());
  ASSERT_EQ(r.written.size(), 2u);
  Image png = read_png_file(dir + "/motion.png");
  for (int s = 0; s < 3; ++s) EXPECT_GT(pixels_near(png, segment_color(s)), 200) << "segment " << s;
}

}  // namespace
}  // namespace pcmdm::render
