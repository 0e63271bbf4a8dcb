#include "motion/motion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "util/error.h"

namespace pcmdm {
namespace {

void expect_vec_near(const Vec3& a, const Vec3& b, double tol) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], tol) << "component " << k;
}

// root -> a (offset +x) -> b (offset +y)
Skeleton chain3() {
  Skeleton s;
  s.names = {"root", "a", "b"};
  s.parents = {-1, 0, 1};
  s.offsets = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  return s;
}

TEST(Motion, ForwardKinematicsOfThreeJointChainIsHandComputed) {
  Motion m;
  m.resize(2, 3);
  // Frame 0: rest pose at the origin.
  // Frame 1: root at (1,2,3) turned 90 deg about Z, joint a turned 90 deg about X.
  m.root_positions[1] = {1, 2, 3};
  m.rotation(1, 0) = axis_rotation(2, M_PI / 2);
  m.rotation(1, 1) = axis_rotation(0, M_PI / 2);
  const auto p = forward_kinematics(chain3(), m);
  ASSERT_EQ(p.size(), 6u);
  expect_vec_near(p[0], {0, 0, 0}, 0);
  expect_vec_near(p[1], {1, 0, 0}, 0);
  expect_vec_near(p[2], {1, 1, 0}, 0);
  // a = root + Rz(90) (1,0,0) = (1,3,3); b = a + Rz(90) Rx(90) (0,1,0) = a + (0,0,1).
  expect_vec_near(p[3], {1, 2, 3}, 1e-15);
  expect_vec_near(p[4], {1, 3, 3}, 1e-15);
  expect_vec_near(p[5], {1, 3, 4}, 1e-15);
}

TEST(Motion, ForwardKinematicsRefusesMismatchedJointCount) {
  Motion m;
  m.resize(1, 2);
  EXPECT_THROW(forward_kinematics(chain3(), m), Error);
}

TEST(Motion, SliceKeepsFramesAndRate) {
  Motion m;
  m.resize(5, 3);
  m.fps = 20;
  for (int t = 0; t < 5; ++t) {
    m.root_positions[t] = {double(t), 0, 0};
    m.rotation(t, 2) = axis_rotation(0, 0.1 * t);
  }
  const Motion s = m.slice(2, 2);
  EXPECT_EQ(s.n_frames, 2);
  EXPECT_EQ(s.n_joints, 3);
  EXPECT_EQ(s.fps, 20);
  EXPECT_EQ(s.root_positions[0][0], 2);
  EXPECT_EQ(s.rotation(1, 2), m.rotation(3, 2));
  EXPECT_THROW(m.slice(4, 2), Error);
}

TEST(Motion, ResampleFrom120To30TakesEveryFourthFrameExactly) {
  Motion m;
  m.resize(10, 2);
  m.fps = 120;
  for (int t = 0; t < 10; ++t) {
    m.root_positions[t] = {0.1 * t, std::sin(t), 1};
    m.rotation(t, 1) = axis_angle_to_matrix({0.3 * t, 0.1, -0.2 * t});
  }
  const Motion r = resample(m, 30);
  ASSERT_EQ(r.n_frames, 3);  // source frames 0, 4, 8 (frame 9 is not reached)
  EXPECT_EQ(r.fps, 30);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.root_positions[i], m.root_positions[4 * i]);
    EXPECT_EQ(r.rotation(i, 1), m.rotation(4 * i, 1));
  }
}

TEST(Motion, ResampleUpInterpolatesLinearlyAndBySlerp) {
  Motion m;
  m.resize(2, 1);
  m.fps = 30;
  m.root_positions[1] = {2, -4, 6};
  m.rotation(1, 0) = axis_rotation(2, M_PI / 2);
  const Motion r = resample(m, 60);
  ASSERT_EQ(r.n_frames, 3);
  expect_vec_near(r.root_positions[1], {1, -2, 3}, 1e-15);
  const Mat3 half = axis_rotation(2, M_PI / 4);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(r.rotation(1, 0)[i], half[i], 1e-15);
  EXPECT_EQ(r.rotation(2, 0), m.rotation(1, 0));
}

TEST(Motion, ResampleSlerpTakesTheShortArc) {
  Motion m;
  m.resize(2, 1);
  m.fps = 10;
  m.rotation(0, 0) = axis_rotation(2, 170 * M_PI / 180);
  m.rotation(1, 0) = axis_rotation(2, -170 * M_PI / 180);  // 20 degrees away through 180
  const Motion r = resample(m, 20);
  const Mat3 mid = axis_rotation(2, M_PI);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(r.rotation(1, 0)[i], mid[i], 1e-14);
}

TEST(Motion, TransformRootRotatesAndMovesTheRootOnly) {
  Motion m;
  m.resize(1, 2);
  m.root_positions[0] = {1, 0, 0};
  m.rotation(0, 1) = axis_rotation(0, 0.5);
  const Motion t = transform_root(m, axis_rotation(2, M_PI / 2), {0, 0, 2});
  expect_vec_near(t.root_positions[0], {0, 1, 2}, 1e-15);
  EXPECT_EQ(t.rotation(0, 0), axis_rotation(2, M_PI / 2));
  EXPECT_EQ(t.rotation(0, 1), m.rotation(0, 1));
}

}  // namespace
}  // namespace pcmdm
