// Long segments (issue 16): a prompt longer than the model's trained segments is generated as
// consecutive windows of the same text joined by the sampler, and on the shipped model a 20 s walk
// is one continuous motion: with compositional sampling (the default) no join between windows moves
// the body more than the motion's own frame-to-frame steps inside the windows, nor more than a real
// walk's largest step.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/bvh.h"
#include "motion/motion.h"
#include "sampling/segment_windows.h"
#include "sampling/stream_generator.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

TEST(LongSegments, WindowsAreNearEqualNoLongerThanTheTrainedLengthAndCoverThePrompt) {
  EXPECT_EQ(window_lengths(90, 90), std::vector<int>{90});
  EXPECT_EQ(window_lengths(15, 90), std::vector<int>{15});
  EXPECT_EQ(window_lengths(91, 90), (std::vector<int>{46, 45}));
  EXPECT_EQ(window_lengths(600, 90), (std::vector<int>{86, 86, 86, 86, 86, 85, 85}));
  const auto hour = window_lengths(108000, 90);  // 3600 s at 30 fps
  EXPECT_EQ(hour.size(), 1200u);
  EXPECT_EQ(hour.front(), 90);
  EXPECT_EQ(hour.back(), 90);
}

// Mean over joints of how far each joint moves from frame t to t + 1, for every t.
std::vector<double> frame_steps(const std::vector<float>& joints, int frames, int n_joints) {
  std::vector<double> steps;
  for (int t = 0; t + 1 < frames; ++t) {
    double sum = 0;
    for (int j = 0; j < n_joints; ++j) {
      const float* a = &joints[(size_t(t) * n_joints + j) * 3];
      const float* b = a + size_t(n_joints) * 3;
      sum += std::sqrt(double(b[0] - a[0]) * (b[0] - a[0]) + double(b[1] - a[1]) * (b[1] - a[1]) +
                       double(b[2] - a[2]) * (b[2] - a[2]));
    }
    steps.push_back(sum / n_joints);
  }
  return steps;
}

// The largest frame-to-frame step of the real walks in Bandai ds2 (metres), or 0 without the data.
double real_walk_step() {
  const std::string shared = testing::shared_dir();
  if (shared.empty()) return 0;
  double largest = 0;
  for (const char* clip : {"dataset-2_walk_normal_001.bvh", "dataset-2_walk_normal_002.bvh"}) {
    const std::string path = shared + "/data/bandai/ds2/data/" + clip;
    if (!std::filesystem::exists(path)) return 0;
    BvhReadOptions o;
    o.collapse_moving_root = true;
    const BvhClip c = read_bvh(path, o);
    std::vector<float> joints;
    for (const auto& p : forward_kinematics(c.skeleton, c.motion))
      for (double v : p) joints.push_back(float(v * c.skeleton.metres_per_unit));
    for (double s : frame_steps(joints, c.motion.n_frames, c.skeleton.n_joints())) largest = std::max(largest, s);
  }
  return largest;
}

TEST(LongSegments, TwentySecondWalkOnTheShippedModelIsOneContinuousMotion) {
  const std::string dir = std::string(PCMDM_SOURCE_DIR) + "/models/default";
  if (!std::filesystem::exists(dir + "/model.json")) GTEST_SKIP() << "no shipped model in " << dir;
  MotionModel model = MotionModel::load(dir, torch::kCPU);
  const double real = real_walk_step();
  for (const char* sampler : {"compositional", "inpainting"}) {
    SCOPED_TRACE(sampler);
    GenerationOptions o;
    o.sampler = sampler;
    o.steps = 8;  // few steps: the joins, not the quality, are under test
    const GeneratedMotion g = generate_stream(model, {{"walk", 20}}, o);
    ASSERT_EQ(g.prompts.size(), 1u);
    EXPECT_EQ(g.n_frames[0], 600);
    EXPECT_EQ(g.first_frames[0], 0);
    EXPECT_EQ(g.windows[0], 7);
    ASSERT_EQ(g.motion.n_frames, 600);

    const auto steps = frame_steps(g.joints, g.motion.n_frames, g.motion.n_joints);
    std::vector<bool> is_join(steps.size(), false);
    int at = 0;
    for (int n : window_lengths(600, model.max_frames)) {
      at += n;
      if (at < 600) is_join[at - 1] = true;  // the step from a window's last frame to the next's first
    }
    double inside = 0, joins = 0;
    for (size_t t = 0; t < steps.size(); ++t) {
      double& largest = is_join[t] ? joins : inside;
      largest = std::max(largest, steps[t]);
    }
    if (std::string(sampler) == "compositional") {  // the default: joins as smooth as the motion and as real walks
      EXPECT_LE(joins, inside) << "a join moves more than any frame inside a window";
      if (real > 0) EXPECT_LE(joins, real) << "a join moves more than a real walk ever does from one frame to the next";
    } else {
      // Past Inpainting fixes the k overlapped frames' positions (Eq. 8), not the velocity after
      // them: on the shipped model its joins are a hitch of up to 1.3x the largest step inside the
      // windows (docs/SAMPLERS.md). 1.5x still fails a window that restarts the motion (>= 0.1 m).
      EXPECT_LE(joins, 1.5 * inside) << "a join jumps";
    }
    RecordProperty(std::string(sampler) + "_largest_join_m", std::to_string(joins));
    RecordProperty(std::string(sampler) + "_largest_step_inside_m", std::to_string(inside));
    if (real > 0) RecordProperty("real_walk_largest_step_m", std::to_string(real));
  }
}

TEST(LongSegments, SegmentsJsonKeepsOneEntryPerPrompt) {
  const std::string dir = std::string(PCMDM_SOURCE_DIR) + "/models/default";
  if (!std::filesystem::exists(dir + "/model.json")) GTEST_SKIP() << "no shipped model in " << dir;
  MotionModel model = MotionModel::load(dir, torch::kCPU);
  GenerationOptions o;
  o.steps = 2;
  const GeneratedMotion g = generate_stream(model, {{"walk", 7}, {"wave right hand", 2}}, o);
  const std::string out = testing::make_temp_dir("long_segments");
  write_generation(out, g, o);
  const auto j = nlohmann::json::parse(read_file(out + "/segments.json"));
  ASSERT_EQ(j["segments"].size(), 2u);
  EXPECT_EQ(j["segments"][0]["n_frames"], 210);
  EXPECT_EQ(j["segments"][0]["windows"], 3);
  EXPECT_EQ(j["segments"][1]["first_frame"], 210);
  EXPECT_EQ(j["segments"][1]["n_frames"], 60);
  EXPECT_EQ(j["segments"][1]["windows"], 1);
  std::filesystem::remove_all(out);
}

TEST(LongSegments, PromptsBeyondTheHourOrShorterThanTrainedAreRefused) {
  const std::string dir = std::string(PCMDM_SOURCE_DIR) + "/models/default";
  if (!std::filesystem::exists(dir + "/model.json")) GTEST_SKIP() << "no shipped model in " << dir;
  MotionModel model = MotionModel::load(dir, torch::kCPU);
  EXPECT_EQ(stream_frames_for(model, {"walk", 3600}, 0), 108000);
  EXPECT_THROW(stream_frames_for(model, {"walk", 3600.5}, 0), Error);
  EXPECT_THROW(stream_frames_for(model, {"walk", 0.2}, 0), Error);
  EXPECT_THROW(frames_for(model, {"walk", 20}, 0), Error);  // one window: the trained range only
}

}  // namespace
}  // namespace pcmdm
