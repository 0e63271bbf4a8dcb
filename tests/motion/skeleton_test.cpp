#include "motion/skeleton.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "io/npy.h"
#include "motion/motion.h"
#include "test_support.h"
#include "util/error.h"

namespace pcmdm {
namespace {

const std::vector<std::string> kSmplNames = {
    "pelvis",     "left_hip",    "right_hip",    "spine1",     "left_knee",     "right_knee",
    "spine2",     "left_ankle",  "right_ankle",  "spine3",     "left_foot",     "right_foot",
    "neck",       "left_collar", "right_collar", "head",       "left_shoulder", "right_shoulder",
    "left_elbow", "right_elbow", "left_wrist",   "right_wrist"};

std::vector<Vec3> rest_positions(const Skeleton& s) {
  Motion m;
  m.resize(1, s.n_joints());
  return forward_kinematics(s, m);
}

TEST(Skeleton, SmplNeutralHasTheStandardKinematicTree) {
  const Skeleton s = Skeleton::smpl_neutral();
  EXPECT_NO_THROW(s.validate("smpl"));
  EXPECT_EQ(s.names, kSmplNames);
  EXPECT_EQ(s.parents, (std::vector<int>{-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19}));
  EXPECT_EQ(s.up_axis, 2);
  EXPECT_EQ(s.metres_per_unit, 1.0);
  EXPECT_EQ(s.index_of("head"), 15);
  EXPECT_EQ(s.index_of("tail"), -1);
}

TEST(Skeleton, SmplRestBoneLengthsAreTheHumanMl3dMedians) {
  PCMDM_REQUIRE_SHARED(path, "data/humanml3d_sample/new_joints_012314.npy");
  const NpyArray a = read_npy(path);
  const auto v = a.as_double();
  const int frames = int(a.shape[0]);
  const Skeleton s = Skeleton::smpl_neutral();
  std::vector<double> median(22, 0.0);
  for (int j = 1; j < 22; ++j) {
    std::vector<double> len;
    for (int t = 0; t < frames; ++t) {
      const double* c = &v[3 * (size_t(t) * 22 + j)];
      const double* p = &v[3 * (size_t(t) * 22 + s.parents[j])];
      len.push_back(
          std::sqrt((c[0] - p[0]) * (c[0] - p[0]) + (c[1] - p[1]) * (c[1] - p[1]) + (c[2] - p[2]) * (c[2] - p[2])));
    }
    std::nth_element(len.begin(), len.begin() + frames / 2, len.end());
    median[j] = len[frames / 2];
  }
  const auto rest = rest_positions(s);
  for (int j = 1; j < 22; ++j) {
    // Left/right pairs get the mean of their two medians (the skeleton is symmetric).
    const std::string& n = s.names[j];
    double expected = median[j];
    if (n.rfind("left_", 0) == 0) expected = 0.5 * (median[j] + median[s.index_of("right_" + n.substr(5))]);
    if (n.rfind("right_", 0) == 0) expected = 0.5 * (median[j] + median[s.index_of("left_" + n.substr(6))]);
    EXPECT_NEAR(norm(sub(rest[j], rest[s.parents[j]])), expected, 1e-3) << n;
  }
}

TEST(Skeleton, SmplRestPoseIsLeftRightMirrorImage) {
  const Skeleton s = Skeleton::smpl_neutral();
  const auto rest = rest_positions(s);
  for (int j = 0; j < 22; ++j) {
    const std::string& n = s.names[j];
    if (n.rfind("left_", 0) != 0) {
      if (n.rfind("right_", 0) != 0) {
        EXPECT_EQ(rest[j][0], 0.0) << n;  // the spine is on the midline
      }
      continue;
    }
    const Vec3 r = rest[s.index_of("right_" + n.substr(5))];
    EXPECT_EQ(rest[j][0], -r[0]) << n;
    EXPECT_EQ(rest[j][1], r[1]) << n;
    EXPECT_EQ(rest[j][2], r[2]) << n;
    EXPECT_GT(rest[j][0], 0.0) << n;  // the body's left is +X in the SMPL model frame
  }
}

TEST(Skeleton, SmplStandsUpInZupWorldUnderAmassRootOrientation) {
  // AMASS stands the model up with a quarter turn about X (model Y -> world Z).
  const Skeleton s = Skeleton::smpl_neutral();
  Motion m;
  m.resize(1, 22);
  m.rotation(0, 0) = axis_rotation(0, M_PI / 2);
  const auto p = forward_kinematics(s, m);
  const double head = p[s.index_of("head")][2], ankle = p[s.index_of("left_ankle")][2];
  EXPECT_GT(head - ankle, 1.4);
  EXPECT_LT(head - ankle, 1.9);
  EXPECT_LT(p[s.index_of("left_foot")][1], p[s.index_of("left_ankle")][1]);  // toes point to -Y
}

TEST(Skeleton, ValidateNamesTheProblem) {
  Skeleton s = Skeleton::smpl_neutral();
  s.parents[4] = 7;
  try {
    s.validate("walk.bvh");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("walk.bvh"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("left_knee"), std::string::npos);
  }
  s = Skeleton::smpl_neutral();
  s.offsets.pop_back();
  EXPECT_THROW(s.validate("x"), Error);
  s = Skeleton::smpl_neutral();
  s.names[3] = "pelvis";
  EXPECT_THROW(s.validate("x"), Error);
  s = Skeleton::smpl_neutral();
  s.parents[0] = 0;
  EXPECT_THROW(s.validate("x"), Error);
  EXPECT_THROW(Skeleton().validate("x"), Error);
}

}  // namespace
}  // namespace pcmdm
