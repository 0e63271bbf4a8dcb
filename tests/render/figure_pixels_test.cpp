// Pixel-level checks of what a rendered frame shows: the figure where its joints project, the
// background everywhere else, the camera keeping the motion in view, colours by segment.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/render_motion.h"
#include "render/scene.h"
#include "render_test_motions.h"

namespace pcmdm::render {
namespace {

RenderOptions bare() {
  RenderOptions o;
  o.ground = false;
  o.labels = false;
  return o;
}

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0;
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

bool same_pixel(const Image& a, const Image& b, int x, int y) {
  return std::equal(a.pixel(x, y), a.pixel(x, y) + 3, b.pixel(x, y));
}

double colour_distance(const Image& img, int x, int y, const Color& c) {
  const uint8_t* p = img.pixel(x, y);
  return std::abs(p[0] - c.r) + std::abs(p[1] - c.g) + std::abs(p[2] - c.b);
}

TEST(FigurePixels, SinglePoseCoversItsProjectedJointsAndLeavesBackgroundElsewhere) {
  RenderInput in = testing::plus_figure(1, 0.0);
  Animation anim(in, bare(), 200, 1);
  Image frame = anim.frame(0);
  Image sky(200, 200);
  draw_sky(sky, SceneStyle{});
  const Camera& cam = anim.camera(0);
  std::vector<Vec2> px;
  double z_min = 1e9;
  for (int j = 0; j < 5; ++j) {
    px.push_back(cam.project(in.joint(0, j)));
    z_min = std::min(z_min, cam.depth(in.joint(0, j)));
  }
  for (const Vec2& p : px) {
    ASSERT_TRUE(frame.contains(int(p.x), int(p.y)));
    EXPECT_FALSE(same_pixel(frame, sky, int(p.x), int(p.y))) << "no figure at joint pixel " << p.x << "," << p.y;
  }
  // Nothing is drawn farther from every bone than the widest stroke (head disc + outline).
  const double reach = 0.085 * cam.f / z_min + 1 + 2;
  int far_pixels = 0;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      double d = 1e9;
      for (int j = 1; j < 5; ++j) d = std::min(d, distance_to_segment({x + 0.5, y + 0.5}, px[0], px[j]));
      if (d <= reach) continue;
      ++far_pixels;
      ASSERT_TRUE(same_pixel(frame, sky, x, y)) << "stray pixel at " << x << "," << y;
    }
  EXPECT_GT(far_pixels, 200 * 200 / 2);
  // The hip (a plain "centre" joint) is filled with the first segment's colour.
  EXPECT_LT(colour_distance(frame, int(px[0].x), int(px[0].y), segment_color(0)), 6);
}

TEST(FigurePixels, UnknownSkeletonDrawsJointsButNoBones) {
  RenderInput in;
  in.n_frames = 1, in.n_joints = 3;  // no parents and no known skeleton with 3 joints
  in.joints = {0, 0, 0, 1, 1, 0, 2, 0, 0};
  Animation anim(in, bare(), 200, 1);
  Image frame = anim.frame(0), sky(200, 200);
  draw_sky(sky, SceneStyle{});
  Vec2 a = anim.camera(0).project(in.joint(0, 0)), b = anim.camera(0).project(in.joint(0, 1));
  EXPECT_FALSE(same_pixel(frame, sky, int(a.x), int(a.y)));
  EXPECT_FALSE(same_pixel(frame, sky, int(b.x), int(b.y)));
  const int mx = int((a.x + b.x) / 2), my = int((a.y + b.y) / 2);
  EXPECT_TRUE(same_pixel(frame, sky, mx, my)) << "a bone was drawn between unrelated joints";
}

TEST(FigurePixels, OneFrameMotionRendersEveryOutput) {
  RenderInput in = testing::plus_figure(1, 0.0);
  RenderOptions opt;
  opt.image_width = 300;
  Image still = render_still(in, opt);
  EXPECT_EQ(still.width, 300);
  Animation anim(in, opt, 64, 1);
  EXPECT_EQ(anim.n_frames(), 1);
  EXPECT_EQ(anim.gif_delays(), (std::vector<int>{3}));
}

// Every joint of every frame, seen by that frame's camera, lands inside the picture.
void expect_all_joints_in_view(const RenderInput& in, const Animation& anim, int size) {
  double lo_y = 1e9, hi_y = -1e9;
  for (int i = 0; i < anim.n_frames(); ++i)
    for (int j = 0; j < in.n_joints; ++j) {
      Vec2 p = anim.camera(i).project(in.joint(anim.source_frame(i), j));
      ASSERT_GE(p.x, 0);
      ASSERT_LT(p.x, size);
      ASSERT_GE(p.y, 0);
      ASSERT_LT(p.y, size);
      lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
    }
  EXPECT_GT(hi_y - lo_y, 0.25 * size) << "the figure should not be tiny";
}

TEST(FigurePixels, FixedCameraKeepsAShortMotionInView) {
  RenderInput in = testing::plus_figure(30, 0.02);  // 0.6 m: the camera stays put
  Animation anim(in, RenderOptions{}, 240, 1);
  for (int i = 1; i < anim.n_frames(); ++i) EXPECT_EQ(anim.camera(i).eye, anim.camera(0).eye);
  expect_all_joints_in_view(in, anim, 240);
}

TEST(FigurePixels, FollowingCameraKeepsALongWalkInViewAndMovesSmoothly) {
  RenderInput in = testing::plus_figure(300, 0.04);  // 12 m: the camera follows the root
  Animation anim(in, RenderOptions{}, 240, 1);
  expect_all_joints_in_view(in, anim, 240);
  EXPECT_GT(anim.camera(299).eye[0] - anim.camera(0).eye[0], 8.0);
  for (int i = 1; i < anim.n_frames(); ++i)
    EXPECT_LE(std::abs(anim.camera(i).eye[0] - anim.camera(i - 1).eye[0]), 0.04 + 1e-5);  // float32 joints
}

// Pixels (nearly) exactly in each segment's colour.
void count_segment_pixels(const Image& img, int n_segments, std::vector<int>* counts) {
  counts->assign(n_segments, 0);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int s = 0; s < n_segments; ++s)
        if (colour_distance(img, x, y, segment_color(s)) < 6) ++(*counts)[s];
}

TEST(FigurePixels, GifFramesShowEachSegmentsColourForItsFrames) {
  RenderInput in = testing::plus_figure(40, 0.0);
  in.segments = {{"walk", 0, 30}, {"wave", 30, 10}};
  Animation anim(in, bare(), 160, 1);
  int frames_a = 0, frames_b = 0;
  for (int i = 0; i < anim.n_frames(); ++i) {
    std::vector<int> c;
    count_segment_pixels(anim.frame(i), 2, &c);
    if (c[0] > 0 && c[1] == 0) ++frames_a;
    if (c[1] > 0 && c[0] == 0) ++frames_b;
  }
  EXPECT_EQ(frames_a, 30);
  EXPECT_EQ(frames_b, 10);
}

TEST(FigurePixels, StripColoursFollowTheSegmentsInProportion) {
  // 8 panels over 40 frames sample frames 0, 6, 11, 17, 22, 28 (segment 1) and 33, 39 (segment 2).
  RenderInput in = testing::plus_figure(40, 0.0);
  in.segments = {{"walk", 0, 30}, {"wave", 30, 10}};
  RenderOptions opt = bare();
  opt.strip_panels = 8;
  opt.strip_columns = 8;
  opt.image_width = 800;
  std::vector<int> c;
  count_segment_pixels(render_strip(in, opt), 2, &c);
  ASSERT_GT(c[1], 0);
  EXPECT_NEAR(double(c[0]) / c[1], 3.0, 0.15);
}

}  // namespace
}  // namespace pcmdm::render
