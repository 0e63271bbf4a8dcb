// Reading what to render: joint arrays, segments.json, known skeletons, clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "render/known_skeletons.h"
#include "render/render_input.h"
#include "util/error.h"

namespace pcmdm::render {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    return e.what();
  }
  return "";
}

TEST(RenderInput, WrongShapeIsRejectedNamingTheShape) {
  std::string msg = error_of([] { render_input_from_array({170, 22}, std::vector<float>(170 * 22), "j.npy"); });
  EXPECT_EQ(msg, "j.npy: expected joint positions of shape (frames, joints, 3), found (170, 22)");
  msg = error_of([] { render_input_from_array({4, 2, 6}, std::vector<float>(48), "j.npy"); });
  EXPECT_NE(msg.find("(4, 2, 6)"), std::string::npos);
}

TEST(RenderInput, NanIsRejectedNamingFrameAndJoint) {
  std::vector<float> v(3 * 2 * 3, 0.f);
  v[(2 * 2 + 1) * 3 + 1] = std::nanf("");
  std::string msg = error_of([&] { render_input_from_array({3, 2, 3}, v, "j.npy"); });
  EXPECT_EQ(msg, "j.npy: joint position is not finite (NaN or inf) at frame 2, joint 1");
}

TEST(RenderInput, SegmentsJsonGivesFpsParentsSegmentsAndCaption) {
  RenderInput in = render_input_from_array({10, 3, 3}, std::vector<float>(90, 0.f), "j.npy");
  apply_segments_json(R"({"fps": 20, "sampler": "compositional", "steps": 50, "seed": 7,
      "parents": [-1, 0, 1],
      "segments": [{"text": "walk", "first_frame": 0, "n_frames": 6},
                   {"text": "sit down", "first_frame": 6, "n_frames": 4}]})",
                      "segments.json", in);
  EXPECT_EQ(in.fps, 20);
  EXPECT_EQ(in.parents, (std::vector<int>{-1, 0, 1}));
  ASSERT_EQ(in.segments.size(), 2u);
  EXPECT_EQ(in.segments[1].text, "sit down");
  EXPECT_EQ(in.segments[1].first_frame, 6);
  EXPECT_EQ(in.caption, "compositional sampler, 50 steps, seed 7");
  EXPECT_EQ(in.segment_of(5), 0);
  EXPECT_EQ(in.segment_of(6), 1);
  in.validate("out");
}

TEST(RenderInput, SegmentPastTheEndAndBadParentsAreRejected) {
  RenderInput in = render_input_from_array({10, 3, 3}, std::vector<float>(90, 0.f), "j.npy");
  in.segments = {{"walk", 4, 7}};
  EXPECT_EQ(error_of([&] { in.validate("out"); }), "out: segment 0 (frames 4..11) is outside the motion's 10 frames");
  in.segments.clear();
  in.parents = {-1, 0};
  EXPECT_NE(error_of([&] { in.validate("out"); }).find("parents lists 2 joints, motion has 3"), std::string::npos);
  EXPECT_NE(error_of([&] { apply_segments_json("{\"fps\": ", "s.json", in); }).find("s.json: invalid JSON"),
            std::string::npos);
}

TEST(KnownSkeletons, ParentsByJointCount) {
  EXPECT_EQ(known_parents(22),
            (std::vector<int>{-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19}));
  EXPECT_EQ(known_parents(21),
            (std::vector<int>{-1, 0, 1, 2, 3, 2, 5, 6, 7, 2, 9, 10, 11, 0, 13, 14, 15, 0, 17, 18, 19}));
  EXPECT_TRUE(known_parents(31).empty());
  SkeletonStyle s = skeleton_style(22, {});
  EXPECT_EQ(s.head, 15);
  EXPECT_EQ(s.sides[20], Side::Left);                      // left wrist
  EXPECT_EQ(s.sides[21], Side::Right);                     // right wrist
  EXPECT_EQ(skeleton_style(21, {}).sides[8], Side::Left);  // Hand_L
}

}  // namespace
}  // namespace pcmdm::render
