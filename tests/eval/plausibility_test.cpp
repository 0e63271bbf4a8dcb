// The plausibility measures inside segments (jerk, foot skating, root speed, body motion) on
// hand-made tracks.
#include <gtest/gtest.h>

#include <cmath>

#include "eval/metrics.h"

namespace pcmdm {
namespace {

// One joint (the root) moving along x at `speed` m/s, plus two "feet" given per frame.
JointTrack walker(int frames, double fps, double speed, const std::vector<double>& foot_x,
                  const std::vector<double>& foot_y) {
  JointTrack t;
  t.n_frames = frames, t.n_joints = 3;
  t.xyz.assign(size_t(frames) * 9, 0.0);
  for (int f = 0; f < frames; ++f) {
    t.at(f, 0)[0] = speed * f / fps, t.at(f, 0)[1] = 0.9;
    t.at(f, 1)[0] = foot_x[size_t(f)], t.at(f, 1)[1] = foot_y[size_t(f)];
    t.at(f, 2)[0] = foot_x[size_t(f)], t.at(f, 2)[1] = foot_y[size_t(f)] + 1.0;  // always in the air
  }
  return t;
}

TEST(Plausibility, RootSpeedOfAUniformWalk) {
  const std::vector<double> zero(30, 0.0);
  const JointTrack t = walker(30, 30, 1.5, zero, zero);
  EXPECT_NEAR(mean_root_speed(t, 30, 0, 30), 1.5, 1e-12);
  EXPECT_NEAR(mean_root_speed(t, 30, 10, 5), 1.5, 1e-12);
}

TEST(Plausibility, FootJointsAreFoundByName) {
  EXPECT_EQ(foot_joints({"Hips", "Foot_L", "Toes_L", "Hand_L", "LeftToeBase", "L_Ankle", "Neck"}),
            (std::vector<int>{1, 2, 4, 5}));
}

TEST(Plausibility, AStandingFootDoesNotSkateAndASlidingOneDoes) {
  const int n = 40;
  std::vector<double> still(n, 0.2), slide(n), ground(n, 0.0);
  for (int f = 0; f < n; ++f) slide[size_t(f)] = 0.05 * f;  // 1.5 m/s at 30 fps, on the floor
  const FootSkating ok = foot_skating(walker(n, 30, 1.0, still, ground), {1, 2}, 30, 0, n);
  EXPECT_EQ(ok.skating, 0);
  EXPECT_EQ(ok.contact, n - 1);  // foot 2 is a metre up, never in contact
  const FootSkating bad = foot_skating(walker(n, 30, 1.0, slide, ground), {1, 2}, 30, 0, n);
  EXPECT_EQ(bad.skating, n - 1);
  EXPECT_DOUBLE_EQ(bad.ratio(), 1.0);
}

TEST(Plausibility, ALiftedFootIsNotInContact) {
  const int n = 20;
  std::vector<double> slide(n), height(n);
  for (int f = 0; f < n; ++f) slide[size_t(f)] = 0.05 * f, height[size_t(f)] = f < 2 ? 0.0 : 0.3;
  const FootSkating s = foot_skating(walker(n, 30, 1.0, slide, height), {1}, 30, 0, n);
  EXPECT_EQ(s.contact, 1);  // only frame 1 is near the floor
}

TEST(Plausibility, SegmentJerkOfACubicIsItsThirdDifference) {
  const int n = 12;
  std::vector<double> x(n), zero(n, 0.0);
  for (int f = 0; f < n; ++f) x[size_t(f)] = 0.001 * f * f * f;  // third difference 0.006 everywhere
  JointTrack t = walker(n, 30, 0.0, x, zero);
  const SegmentJerk j = segment_jerk(t, 0, n);
  EXPECT_EQ(j.values, n - 3);
  EXPECT_NEAR(j.mean, 0.006, 1e-12);  // max over joints: the two feet move the same
  EXPECT_NEAR(j.peak, 0.006, 1e-12);
  EXPECT_EQ(segment_jerk(t, 0, 3).values, 0);
}

TEST(Plausibility, AFlickerHasALargeJerk) {
  const int n = 12;
  std::vector<double> x(n), zero(n, 0.0);
  for (int f = 0; f < n; ++f) x[size_t(f)] = f % 2 ? 0.01 : -0.01;  // 2 cm period-2 flicker
  const SegmentJerk j = segment_jerk(walker(n, 30, 0.0, x, zero), 0, n);
  EXPECT_NEAR(j.mean, 0.08, 1e-12);  // (1 + 3 + 3 + 1) x 0.01
}

TEST(Plausibility, AHeldPoseHasNoBodyMotionHoweverFarItTravels) {
  const int n = 30;
  std::vector<double> x(n), y(n, 0.0);
  for (int f = 0; f < n; ++f) x[size_t(f)] = 1.5 * f / 30.0;  // the feet travel with the root
  EXPECT_NEAR(body_motion(walker(n, 30, 1.5, x, y), 0, n), 0.0, 1e-12);
}

TEST(Plausibility, BodyMotionIsTheLimbsRmsSweep) {
  const int n = 40;  // a whole number of periods: the mean of a sine over them is 0
  std::vector<double> x(n), y(n, 0.0);
  for (int f = 0; f < n; ++f) x[size_t(f)] = 0.2 * std::sin(2 * M_PI * f / 20.0);  // +-0.2 m, both feet
  const JointTrack t = walker(n, 30, 0.0, x, y);
  EXPECT_NEAR(body_motion(t, 0, n), 0.2 / std::sqrt(2.0), 1e-9);
  // Only the frames asked about count: a half-second still stretch scores 0 inside the same track.
  std::vector<double> x2 = x;
  for (int f = 20; f < n; ++f) x2[size_t(f)] = 0.1;
  const JointTrack t2 = walker(n, 30, 0.0, x2, y);
  EXPECT_NEAR(body_motion(t2, 20, 20), 0.0, 1e-12);
  EXPECT_NEAR(body_motion(t2, 0, 20), 0.2 / std::sqrt(2.0), 1e-9);
  EXPECT_EQ(body_motion(t, 0, 1), 0.0);
}

TEST(Plausibility, BodyMotionOverSomeJointsCountsOnlyThoseAndTheLargestJointMotionIsOneJoints) {
  const int n = 40;
  std::vector<double> x(n), y(n, 0.0);
  for (int f = 0; f < n; ++f) x[size_t(f)] = 0.2 * std::sin(2 * M_PI * f / 20.0);
  JointTrack t = walker(n, 30, 0.0, x, y);
  for (int f = 0; f < n; ++f) t.at(f, 1)[0] = 0.3;  // joint 1 held, joint 2 sweeps
  EXPECT_NEAR(body_motion(t, 0, n, {1}), 0.0, 1e-12);
  EXPECT_NEAR(body_motion(t, 0, n, {2}), 0.2 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(body_motion(t, 0, n), 0.1 / std::sqrt(2.0), 1e-9);  // the mean over both
  EXPECT_EQ(body_motion(t, 0, n, {}), 0.0);
  // One joint's term, and the largest of them: the most-moving joint's sweep, not the mean.
  EXPECT_NEAR(joint_motion(t, 0, n, 1), 0.0, 1e-12);
  EXPECT_NEAR(joint_motion(t, 0, n, 2), 0.2 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(largest_joint_motion(t, 0, n), 0.2 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(largest_joint_motion(t, 20, 1), 0.0, 1e-12);
}

TEST(Plausibility, TheTorsoIsTheChainFromTheRootToTheHead) {
  // Bandai's skeleton (models/default/model.json): Hips, Spine, Chest, Neck, Head, then the limbs.
  const std::vector<std::string> bandai = {"Hips", "Spine", "Chest", "Neck", "Head", "Shoulder_L", "UpperArm_L",
                                           "LowerArm_L", "Hand_L", "UpperLeg_L"};
  const std::vector<int> bandai_parents = {-1, 0, 1, 2, 3, 2, 5, 6, 7, 0};
  EXPECT_EQ(torso_joints(bandai, bandai_parents), (std::vector<int>{1, 2, 3, 4}));
  // SMPL's order puts the legs and spine joints in between; only the head's ancestors count.
  const std::vector<std::string> smpl = {"pelvis", "left_hip", "right_hip", "spine1", "left_knee", "right_knee",
                                         "spine2", "left_ankle", "right_ankle", "spine3", "left_foot", "right_foot",
                                         "neck", "left_collar", "right_collar", "head"};
  const std::vector<int> smpl_parents = {-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12};
  EXPECT_EQ(torso_joints(smpl, smpl_parents), (std::vector<int>{3, 6, 9, 12, 15}));
  EXPECT_TRUE(torso_joints({"root", "arm", "hand"}, {-1, 0, 1}).empty());
}

}  // namespace
}  // namespace pcmdm
