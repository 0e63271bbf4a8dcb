#include "motion/features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/npy.h"
#include "test_support.h"
#include "util/error.h"

namespace pcmdm {
namespace {

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double m = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// The 90 AMASS frames of the test vectors (30 fps) as a Motion.
Motion amass90(const std::string& dir) {
  const auto aa = read_npy(dir + "/amass90_poses_aa.npy").as_double();
  const auto trans = read_npy(dir + "/amass90_trans.npy").as_double();
  Motion m;
  m.resize(90, 22);
  m.fps = 30;
  for (int t = 0; t < 90; ++t) {
    m.root_positions[t] = {trans[3 * t], trans[3 * t + 1], trans[3 * t + 2]};
    for (int j = 0; j < 22; ++j) {
      const size_t k = 3 * (size_t(t) * 22 + j);
      m.rotation(t, j) = axis_angle_to_matrix({aa[k], aa[k + 1], aa[k + 2]});
    }
  }
  return m;
}

// A Bandai-like Y-up skeleton in centimetres whose Hips needs `rest` to stand (bones along
// local axes that are not the world's), with hips 20 cm apart and the body facing +Z when standing.
Skeleton rotated_rest_skeleton(const Mat3& rest) {
  Skeleton s;
  s.names = {"Hips", "Spine", "UpperLeg_L", "LowerLeg_L", "UpperLeg_R", "LowerLeg_R", "Shoulder_L", "Shoulder_R"};
  s.parents = {-1, 0, 0, 2, 0, 4, 1, 1};
  const Mat3 to_local = transpose(rest);
  s.offsets = {{0, 0, 0},
               apply(to_local, {0, 30, 0}),
               apply(to_local, {10, -5, 1}),
               {0, -40, 0},
               apply(to_local, {-10, -5, 1}),
               {0, -40, 0},
               {8, 15, 0},
               {-8, 15, 0}};
  s.end_sites.assign(8, {0, 0, 0});
  s.has_end_site.assign(8, false);
  s.up_axis = 1;
  s.metres_per_unit = 0.01;
  return s;
}

// A short random motion of that skeleton, standing (root = yaw * small tilt * rest).
Motion random_standing_motion(const Mat3& rest, double yaw, int frames, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 0.1);
  Motion m;
  m.resize(frames, 8);
  for (int t = 0; t < frames; ++t) {
    const Mat3 tilt = axis_angle_to_matrix({n(rng), n(rng), n(rng)});
    m.rotation(t, 0) = matmul(axis_rotation(1, yaw + 0.05 * t), matmul(tilt, rest));
    for (int j = 1; j < 8; ++j) m.rotation(t, j) = axis_angle_to_matrix({n(rng), n(rng), n(rng)});
    m.root_positions[t] = {50 + 3.0 * t + 10 * n(rng), 90 + 10 * n(rng), -20 + 2.0 * t};
  }
  return m;
}

const Mat3 kBandaiLikeRest = matmul(axis_rotation(2, M_PI / 2), axis_rotation(0, -M_PI / 2));

// The body's forward at frame 0 computed independently: (left hip - right hip) x up, normalised.
Vec3 forward_at_frame0(const Skeleton& s, const Motion& m, const std::string& l, const std::string& r) {
  const auto p = forward_kinematics(s, m.slice(0, 1));
  Vec3 up{0, 0, 0};
  up[s.up_axis] = 1;
  const Vec3 f = cross(sub(p[s.index_of(l)], p[s.index_of(r)]), up);
  return scale(f, 1.0 / norm(f));
}

TEST(Features, ReferenceHeadingReproducesAuthorsFeatures) {
  PCMDM_REQUIRE_SHARED(dir, "testvectors");
  const Features f = motion_to_features(Skeleton::smpl_neutral(), amass90(dir), FeatureOptions::smpl_reference());
  ASSERT_EQ(f.n_frames, 90);
  ASSERT_EQ(f.dim, 135);
  EXPECT_LT(max_abs_diff(f.values, read_npy(dir + "/amass90_features.npy").as_double()), 1e-12);
}

TEST(Features, ReferenceHeadingIsUpComponentOfRootAxisAnglePlusQuarterTurn) {
  PCMDM_REQUIRE_SHARED(dir, "testvectors");
  const Mat3 h = canonical_heading(Skeleton::smpl_neutral(), amass90(dir), FeatureOptions::smpl_reference());
  const Mat3 expected = axis_rotation(2, 3.7249343214571877);  // theta quoted in the README
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(h[i], expected[i], 1e-14);
}

TEST(Features, InverseReproducesAuthorsInverse) {
  PCMDM_REQUIRE_SHARED(dir, "testvectors");
  const NpyArray fa = read_npy(dir + "/amass90_features.npy");
  Features f{90, 135, fa.as_double()};
  const Motion m = features_to_motion(Skeleton::smpl_neutral(), f, 30);
  std::vector<double> rots, trans;
  for (const Mat3& r : m.rotations) rots.insert(rots.end(), r.begin(), r.end());
  for (const Vec3& p : m.root_positions) trans.insert(trans.end(), p.begin(), p.end());
  EXPECT_LT(max_abs_diff(rots, read_npy(dir + "/amass90_inverse_rots.npy").as_double()), 1e-12);
  EXPECT_LT(max_abs_diff(trans, read_npy(dir + "/amass90_inverse_trans.npy").as_double()), 1e-12);
  EXPECT_EQ(m.fps, 30);
}

TEST(Features, ReferenceRoundTripToFloatPrecision) {
  PCMDM_REQUIRE_SHARED(dir, "testvectors");
  const Skeleton smpl = Skeleton::smpl_neutral();
  const Motion original = amass90(dir);
  const Features f = motion_to_features(smpl, original, FeatureOptions::smpl_reference());
  const Motion canonical = features_to_motion(smpl, f, 30);
  // The inverse stays canonical: re-encoding it without a heading gives the same features...
  const Features again = motion_to_features(smpl, canonical, {HeadingMode::None, false});
  EXPECT_LT(max_abs_diff(again.values, f.values), 1e-13);
  // ...and putting frame 0's heading and position back recovers the original motion.
  const Mat3 h = canonical_heading(smpl, original, FeatureOptions::smpl_reference());
  const Vec3 start{original.root_positions[0][0], original.root_positions[0][1], 0};
  const Motion restored = transform_root(canonical, h, start);
  for (int t = 0; t < 90; ++t) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(restored.root_positions[t][k], original.root_positions[t][k], 1e-12);
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(restored.rotation(t, 0)[i], original.rotation(t, 0)[i], 1e-13);
  }
  const Features f2 = motion_to_features(smpl, restored, FeatureOptions::smpl_reference());
  EXPECT_LT(max_abs_diff(f2.values, f.values), 1e-12);
}

TEST(Features, RobustRoundTripIsIdempotentOnRealMotion) {
  PCMDM_REQUIRE_SHARED(dir, "testvectors");
  const Skeleton smpl = Skeleton::smpl_neutral();
  const FeatureOptions robust{HeadingMode::Robust, false};
  const Features f = motion_to_features(smpl, amass90(dir), robust);
  const Features again = motion_to_features(smpl, features_to_motion(smpl, f, 30), robust);
  EXPECT_LT(max_abs_diff(again.values, f.values), 1e-12);
}

TEST(Features, RobustFeaturesIgnoreInitialYawOnSmpl) {
  PCMDM_REQUIRE_SHARED(dir, "testvectors");
  const Skeleton smpl = Skeleton::smpl_neutral();
  const Motion m = amass90(dir);
  for (bool quarter : {false, true}) {
    const FeatureOptions robust{HeadingMode::Robust, quarter};
    const Features f = motion_to_features(smpl, m, robust);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI), shift(-5, 5);
    for (int trial = 0; trial < 5; ++trial) {
      const Motion turned = transform_root(m, axis_rotation(2, yaw(rng)), {shift(rng), shift(rng), 0});
      EXPECT_LT(max_abs_diff(motion_to_features(smpl, turned, robust).values, f.values), 1e-12);
    }
  }
}

TEST(Features, RobustPutsSmplForwardAlongMinusY) {
  PCMDM_REQUIRE_SHARED(dir, "testvectors");
  const Skeleton smpl = Skeleton::smpl_neutral();
  const Motion m = amass90(dir);
  for (double yaw : {0.0, 1.0, 2.5, -2.0}) {
    const Motion turned = transform_root(m, axis_rotation(2, yaw), {0, 0, 0});
    const Features f = motion_to_features(smpl, turned, {HeadingMode::Robust, false});
    const Vec3 fwd = forward_at_frame0(smpl, features_to_motion(smpl, f, 30), "left_hip", "right_hip");
    EXPECT_NEAR(fwd[0], 0.0, 1e-12);
    EXPECT_NEAR(fwd[1], -1.0, 1e-12);
  }
}

TEST(Features, RobustHeadingOfRotatedRestSkeletonIsItsTrueYaw) {
  const Skeleton s = rotated_rest_skeleton(kBandaiLikeRest);
  for (double yaw : {0.0, 0.7, M_PI / 2, -2.9}) {
    Motion m;
    m.resize(1, 8);
    m.rotation(0, 0) = matmul(axis_rotation(1, yaw), kBandaiLikeRest);
    const Mat3 h = canonical_heading(s, m, {HeadingMode::Robust, false});
    const Mat3 expected = axis_rotation(1, yaw);
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(h[i], expected[i], 1e-12) << "yaw " << yaw;
  }
}

TEST(Features, RobustFeaturesOfYupSkeletonIgnoreYawAndFacePlusZ) {
  const Skeleton s = rotated_rest_skeleton(kBandaiLikeRest);
  const FeatureOptions robust{HeadingMode::Robust, false};
  const Motion m = random_standing_motion(kBandaiLikeRest, 0.3, 12, 5);
  const Features f = motion_to_features(s, m, robust);
  for (double yaw : {1.0, -2.0, 3.0}) {
    const Motion turned = transform_root(m, axis_rotation(1, yaw), {7, 0, -3});
    EXPECT_LT(max_abs_diff(motion_to_features(s, turned, robust).values, f.values), 1e-12);
  }
  const Motion canonical = features_to_motion(s, f, 30);
  const Vec3 fwd = forward_at_frame0(s, canonical, "UpperLeg_L", "UpperLeg_R");
  EXPECT_NEAR(fwd[0], 0.0, 1e-12);
  EXPECT_NEAR(fwd[2], 1.0, 1e-12);
  // Round trip of the Y-up features, in metres, back through centimetres.
  EXPECT_LT(max_abs_diff(motion_to_features(s, canonical, robust).values, f.values), 1e-12);
}

TEST(Features, YupHeightAndVelocityAreInMetresAlongTheBodyHeading) {
  const Skeleton s = rotated_rest_skeleton(kBandaiLikeRest);
  Motion m;
  m.resize(2, 8);
  // Facing world +X (a quarter turn about Y from +Z), so its left is world -Z; it steps 5 cm
  // forward (+x) and 2 cm to its left (-z), and rises 1 cm.
  for (int t = 0; t < 2; ++t) m.rotation(t, 0) = matmul(axis_rotation(1, M_PI / 2), kBandaiLikeRest);
  m.root_positions[0] = {100, 90, 40};
  m.root_positions[1] = {105, 91, 38};
  const Features f = motion_to_features(s, m, {HeadingMode::Robust, false});
  EXPECT_NEAR(f.row(0)[0], 0.90, 1e-15);
  EXPECT_EQ(f.row(0)[1], 0.0);
  EXPECT_EQ(f.row(0)[2], 0.0);
  EXPECT_NEAR(f.row(1)[0], 0.91, 1e-15);
  // Canonically the body faces +Z with its left along +X: forward 5 cm -> z = 0.05, left 2 cm -> x = 0.02.
  EXPECT_NEAR(f.row(1)[1], 0.02, 1e-15);
  EXPECT_NEAR(f.row(1)[2], 0.05, 1e-15);
}

TEST(Features, SplitOfOneClipKeepsFirstFrameAndRealVelocity) {
  PCMDM_REQUIRE_SHARED(dir, "testvectors");
  const Skeleton smpl = Skeleton::smpl_neutral();
  const Motion m = amass90(dir);
  const Features whole = motion_to_features(smpl, m, FeatureOptions::smpl_reference());
  const auto parts = split_features(whole, {45, 45});
  ASSERT_EQ(parts.size(), 2u);
  const auto ref = read_npy(dir + "/amass90_features.npy").as_double();
  const std::vector<double> first_half(ref.begin(), ref.begin() + 45 * 135),
      second_half(ref.begin() + 45 * 135, ref.end());
  EXPECT_LT(max_abs_diff(parts[0].values, first_half), 1e-12);
  EXPECT_LT(max_abs_diff(parts[1].values, second_half), 1e-12);
  EXPECT_NEAR(parts[1].row(0)[1], 0.0008549426708813, 1e-15);  // README: R_z^T (traj[45] - traj[44])
  EXPECT_NEAR(parts[1].row(0)[2], 0.01693766620808647, 1e-15);
  // The first half is exactly the features of frames 0..44 alone; the second is not (other frame).
  const Features alone0 = motion_to_features(smpl, m.slice(0, 45), FeatureOptions::smpl_reference());
  EXPECT_EQ(alone0.values, parts[0].values);
  const Features alone1 = motion_to_features(smpl, m.slice(45, 45), FeatureOptions::smpl_reference());
  EXPECT_GT(max_abs_diff(alone1.values, parts[1].values), 1e-3);
  EXPECT_THROW(split_features(whole, {45, 44}), Error);
}

TEST(Features, RobustFindsCamelCaseHipsAndFallsBackToRootAxis) {
  Skeleton s;
  s.names = {"Hips", "LHipJoint", "RHipJoint"};
  s.parents = {-1, 0, 0};
  s.offsets = {{0, 0, 0}, {10, -5, 0}, {-10, -5, 0}};
  s.up_axis = 1;
  Motion m;
  m.resize(1, 3);
  m.rotation(0, 0) = axis_rotation(1, 0.4);
  const FeatureOptions robust{HeadingMode::Robust, false};
  Mat3 expected = axis_rotation(1, 0.4);
  Mat3 h = canonical_heading(s, m, robust);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(h[i], expected[i], 1e-14);
  // Hips named so that no side can be told: the root's local +X is taken as the body's left.
  s.names = {"root", "a", "b"};
  s.offsets = {{0, 0, 0}, {0, -5, 0}, {0, -5, 0}};
  m.rotation(0, 0) = axis_rotation(1, -1.1);
  expected = axis_rotation(1, -1.1);
  h = canonical_heading(s, m, robust);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(h[i], expected[i], 1e-14);
}

TEST(Features, InverseRefusesWrongDimension) {
  Features f{2, 10, std::vector<double>(20, 0.0)};
  EXPECT_THROW(features_to_motion(Skeleton::smpl_neutral(), f, 30), Error);
  EXPECT_EQ(feature_dim(22), 135);
}

}  // namespace
}  // namespace pcmdm
