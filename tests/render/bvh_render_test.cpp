// `pcmdm render` on any motion file: a real Bandai BVH and a CMU-layout BVH become the same
// pictures as a generated motion, with the file's own bones, frame rate and a unit chosen from the
// figure's height; two motions are drawn side by side on one clock.
#include <gtest/gtest.h>

#include <filesystem>

#include "render/bvh_input.h"
#include "render/known_skeletons.h"
#include "render/render.h"
#include "render/side_by_side.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm::render {
namespace {

// A CMU-layout figure (6 root channels, ZYX elsewhere, 120 fps), about 30 units tall as CMU's
// files are: hips 17 units up, legs 17 down, spine and head 13 up. The root walks 1 unit a frame.
std::string cmu_figure(int frames) {
  std::string s = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  JOINT LeftUpLeg
  {
    OFFSET 1.5 -1 0
    CHANNELS 3 Zrotation Yrotation Xrotation
    JOINT LeftLeg
    {
      OFFSET 0 -16 0
      CHANNELS 3 Zrotation Yrotation Xrotation
      End Site
      {
        OFFSET 0 -1 0
      }
    }
  }
  JOINT Spine
  {
    OFFSET 0 6 0
    CHANNELS 3 Zrotation Yrotation Xrotation
    JOINT Head
    {
      OFFSET 0 7 0
      CHANNELS 3 Zrotation Yrotation Xrotation
    }
  }
}
MOTION
)";
  s += "Frames: " + std::to_string(frames) + "\nFrame Time: 0.00833333\n";
  for (int t = 0; t < frames; ++t) s += "0 17 " + std::to_string(t) + " 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n";
  return s;
}

TEST(BvhRender, UnitIsTheOneThatMakesTheFigureAboutOnePointSevenMetres) {
  EXPECT_DOUBLE_EQ(guess_metres_per_unit(170), 0.01);          // centimetres (Bandai)
  EXPECT_DOUBLE_EQ(guess_metres_per_unit(1.75), 1.0);          // metres
  EXPECT_DOUBLE_EQ(guess_metres_per_unit(1650), 0.001);        // millimetres
  EXPECT_DOUBLE_EQ(guess_metres_per_unit(67), 0.0254);         // inches
  EXPECT_DOUBLE_EQ(guess_metres_per_unit(30), 0.0254 / 0.45);  // CMU's scaled units
}

TEST(BvhRender, CmuLayoutFileGivesItsOwnBonesFrameRateAndMetres) {
  const std::string dir = testing::make_temp_dir("bvh_render_cmu");
  write_file_atomic(dir + "/walk.bvh", cmu_figure(240));
  const RenderInput in = load_render_input(dir + "/walk.bvh");
  EXPECT_EQ(in.n_joints, 5);
  EXPECT_EQ(in.n_frames, 240);
  EXPECT_DOUBLE_EQ(in.fps, 120);
  EXPECT_EQ(in.parents, (std::vector<int>{-1, 0, 1, 0, 3}));
  ASSERT_EQ(in.segments.size(), 1u);
  EXPECT_EQ(in.segments[0].text, "walk");
  const double m = 0.0254 / 0.45;                   // height 17 + 13 = 30 units at rest (feet at 0, head at 30)
  EXPECT_NEAR(in.joint(0, 0)[1], 17 * m, 1e-5);     // hips
  EXPECT_NEAR(in.joint(0, 4)[1], 30 * m, 1e-5);     // head
  EXPECT_NEAR(in.joint(239, 0)[2], 239 * m, 1e-4);  // the root's travel, in metres
  EXPECT_EQ(default_output_dir(dir + "/walk.bvh"), ".");
  EXPECT_EQ(default_output_name(dir + "/walk.bvh"), "walk");

  RenderOptions opt;
  opt.image_width = 300, opt.gif_size = 64, opt.strip_panels = 2, opt.write_mp4 = false;
  const RenderReport r = render_outputs(dir, in, opt, default_output_name(dir + "/walk.bvh"));
  ASSERT_EQ(r.written.size(), 2u);
  EXPECT_TRUE(std::filesystem::exists(dir + "/walk.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/walk.gif"));
  std::filesystem::remove_all(dir);
}

TEST(BvhRender, RealBandaiClipIsDrawnWithTheBandaiSkeleton) {
  PCMDM_REQUIRE_SHARED(path, "data/bandai/ds2/data/dataset-2_walk_normal_001.bvh");
  const RenderInput in = load_render_input(path);
  EXPECT_EQ(in.n_joints, 21);               // joint_Root folded into Hips
  EXPECT_EQ(in.parents, bandai_parents());  // so the left/right shading of the known skeleton applies
  EXPECT_DOUBLE_EQ(in.fps, 30);
  EXPECT_NE(in.caption.find("1 unit = 0.01 m"), std::string::npos) << in.caption;
  double lo = 1e9, hi = -1e9;
  for (int j = 0; j < in.n_joints; ++j) lo = std::min(lo, in.joint(0, j)[1]), hi = std::max(hi, in.joint(0, j)[1]);
  EXPECT_GT(hi - lo, 1.3);
  EXPECT_LT(hi - lo, 2.0);
}

TEST(BvhRender, TwoMotionsSideBySideShareOneClock) {
  const std::string dir = testing::make_temp_dir("bvh_render_pair");
  write_file_atomic(dir + "/a.bvh", cmu_figure(120));  // 1 s at 120 fps
  write_file_atomic(dir + "/b.bvh", cmu_figure(360));  // 3 s
  const RenderInput a = load_render_input(dir + "/a.bvh"), b = load_render_input(dir + "/b.bvh");
  RenderOptions opt;
  opt.image_width = 400, opt.gif_size = 48, opt.strip_panels = 0, opt.write_mp4 = false;
  const Image still = render_side_by_side_still(a, b, opt);
  EXPECT_EQ(still.width, 400);
  const RenderReport r = render_side_by_side_outputs(dir, "side_by_side", a, b, opt);
  ASSERT_EQ(r.written.size(), 2u);
  EXPECT_TRUE(std::filesystem::exists(dir + "/side_by_side.gif"));
  EXPECT_THROW(render_side_by_side_to_file(dir + "/x.bmp", a, b, opt), Error);
  std::filesystem::remove_all(dir);
}

TEST(BvhRender, MalformedBvhIsOneLineErrorNamingTheFile) {
  const std::string dir = testing::make_temp_dir("bvh_render_bad");
  write_file_atomic(dir + "/bad.bvh", "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n");
  try {
    load_render_input(dir + "/bad.bvh");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("bad.bvh"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_render_input(dir + "/missing.bvh"), Error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pcmdm::render
