#include "motion/mirror.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "io/bvh.h"
#include "motion/features.h"
#include "motion/motion.h"
#include "test_support.h"
#include "util/error.h"

namespace pcmdm {
namespace {

TEST(MirrorText, SwapsLeftAndRightKeepingCase) {
  EXPECT_EQ(mirror_text("walk to the left"), "walk to the right");
  EXPECT_EQ(mirror_text("Wave the right hand, then turn LEFT."), "Wave the left hand, then turn RIGHT.");
  EXPECT_EQ(mirror_text("step leftwards and spin clockwise"), "step rightwards and spin counterclockwise");
  EXPECT_EQ(mirror_text("spin counter-clockwise"), "spin clockwise");
  EXPECT_EQ(mirror_text("turn anticlockwise"), "turn clockwise");
  EXPECT_EQ(mirror_text("a bright, uplifting walk"), "a bright, uplifting walk");  // not inside words
  EXPECT_EQ(mirror_text(mirror_text("walk and turn right")), "walk and turn right");
}

TEST(MirrorPartners, PairsJointsBySideName) {
  const Skeleton smpl = Skeleton::smpl_neutral();
  const std::vector<int> p = mirror_partners(smpl, "smpl");
  EXPECT_EQ(p[smpl.index_of("left_hip")], smpl.index_of("right_hip"));
  EXPECT_EQ(p[smpl.index_of("right_wrist")], smpl.index_of("left_wrist"));
  EXPECT_EQ(p[0], 0);
  EXPECT_EQ(p[smpl.index_of("head")], smpl.index_of("head"));

  Skeleton cmu;  // CMU-style "LHipJoint" / "RHipJoint" and "LeftUpLeg" / "RightUpLeg"
  cmu.names = {"Hips", "LHipJoint", "LeftUpLeg", "RHipJoint", "RightUpLeg"};
  cmu.parents = {-1, 0, 1, 0, 3};
  cmu.offsets.assign(5, Vec3{0, 0, 0});
  const std::vector<int> q = mirror_partners(cmu, "cmu");
  EXPECT_EQ(q, (std::vector<int>{0, 3, 4, 1, 2}));

  Skeleton lopsided = cmu;  // the right hip joint hangs off the left leg
  lopsided.parents = {-1, 0, 1, 2, 3};
  EXPECT_THROW(mirror_partners(lopsided, "lopsided"), Error);
  Skeleton one_sided = cmu;
  one_sided.names[4] = "RightKnee";
  EXPECT_THROW(mirror_partners(one_sided, "one-sided"), Error);
}

struct BandaiTake {
  Skeleton skeleton;
  Motion motion;
  Features features;
};

BandaiTake read_take(const std::string& path) {
  BvhReadOptions opt;
  opt.collapse_moving_root = true;  // as prepare does for Bandai
  BvhClip clip = read_bvh(path, opt);
  BandaiTake take{clip.skeleton, clip.motion, {}};
  take.features = motion_to_features(take.skeleton, take.motion, FeatureOptions{HeadingMode::Robust, false});
  return take;
}

std::vector<float> to_float(const Features& f) { return std::vector<float>(f.values.begin(), f.values.end()); }

// Bandai's rig gives each side its own local axes, so the reflections must come out of the data.
// The mirrored features, decoded and posed, must put every joint at the mirror image of its
// partner's position, frame by frame.
TEST(Mirror, BandaiTakeMirrorsJointByJoint) {
  PCMDM_REQUIRE_SHARED(data, "data/bandai/ds1/data");
  const std::vector<std::string> stems = {"dataset-1_walk-left_active_001", "dataset-1_walk-right_active_001",
                                          "dataset-1_bow_feminine_001"};
  std::vector<BandaiTake> takes;
  for (const std::string& s : stems) takes.push_back(read_take(data + "/" + s + ".bvh"));
  const Skeleton& sk = takes[0].skeleton;
  MirrorFinder finder(sk, "bandai");
  for (const BandaiTake& t : takes) {
    const std::vector<float> rows = to_float(t.features);
    finder.add(rows.data(), t.features.n_frames, 3);
  }
  const Mirror mirror = finder.build();
  EXPECT_EQ(mirror.partner[sk.index_of("UpperArm_L")], sk.index_of("UpperArm_R"));
  // Bandai's axes: the hips' local Y is lateral, the spine's Z, and each limb's frame is its
  // partner's turned half a turn (docs/TRAINING.md, "Mirroring").
  EXPECT_EQ(mirror.reflection[sk.index_of("Hips")], (Mat3{1, 0, 0, 0, -1, 0, 0, 0, 1}));
  EXPECT_EQ(mirror.reflection[sk.index_of("Spine")], (Mat3{1, 0, 0, 0, 1, 0, 0, 0, -1}));
  for (const char* limb : {"UpperArm_L", "LowerArm_R", "UpperLeg_L", "Foot_R"})
    EXPECT_EQ(mirror.reflection[sk.index_of(limb)], (Mat3{-1, 0, 0, 0, -1, 0, 0, 0, -1})) << limb;

  const BandaiTake& take = takes[0];
  const int T = take.features.n_frames, D = take.features.dim, J = sk.n_joints();
  const std::vector<float> rows = to_float(take.features);
  std::vector<float> mirrored(rows.size()), twice(rows.size());
  for (int t = 0; t < T; ++t) mirror_frame(mirror, &rows[size_t(t) * D], &mirrored[size_t(t) * D]);
  for (int t = 0; t < T; ++t) mirror_frame(mirror, &mirrored[size_t(t) * D], &twice[size_t(t) * D]);
  double back = 0;
  for (size_t i = 0; i < rows.size(); ++i) back = std::max(back, double(std::abs(twice[i] - rows[i])));
  EXPECT_LT(back, 1e-5) << "mirroring twice must give the take back";

  Features original, image;
  original.n_frames = image.n_frames = T;
  original.dim = image.dim = D;
  original.values.assign(rows.begin(), rows.end());
  image.values.assign(mirrored.begin(), mirrored.end());
  const std::vector<Vec3> p = forward_kinematics(sk, features_to_motion(sk, original, 30));
  const std::vector<Vec3> q = forward_kinematics(sk, features_to_motion(sk, image, 30));
  double worst = 0, travel = 0;
  for (int t = 0; t < T; ++t)
    for (int j = 0; j < J; ++j) {
      const Vec3 expected = apply(mirror.world, p[size_t(t) * J + j]);
      worst = std::max(worst, norm(sub(expected, q[size_t(t) * J + mirror.partner[j]])));
    }
  for (int t = 1; t < T; ++t) travel = std::max(travel, std::abs(p[size_t(t) * J][0] - p[0][0]));
  EXPECT_LT(worst, 0.5) << "cm: a joint of the mirrored take is off its partner's mirror image";
  EXPECT_GT(travel, 50.0) << "cm: the walk to the left should travel sideways (the test would not test)";

  // The mirror image still faces the canonical forward at frame 0: canonicalising it again
  // changes nothing.
  const Motion mirrored_motion = features_to_motion(sk, image, 30);
  const Features again = motion_to_features(sk, mirrored_motion, FeatureOptions{HeadingMode::Robust, false});
  double drift = 0;
  for (size_t i = 0; i < again.values.size(); ++i) drift = std::max(drift, std::abs(again.values[i] - image.values[i]));
  EXPECT_LT(drift, 1e-3);
}

Mat3 mean_rotation(const Mat3& sum) {  // the rotation nearest a sum of rotations (Gram-Schmidt)
  return rotation_6d_to_matrix(Rot6d{sum[0], sum[1], sum[2], sum[3], sum[4], sum[5]});
}

double angle_degrees(const Mat3& a, const Mat3& b) {
  const Mat3 r = matmul(transpose(a), b);
  return std::acos(std::clamp((r[0] + r[4] + r[8] - 1) / 2, -1.0, 1.0)) * 180 / M_PI;
}

// The roll about each bone is chosen from the data: the mirrored "walk to the left" takes must
// pose like the real "walk to the right" takes of the same styles, joint by joint on average,
// closer than the unmirrored ones do for the joints that lead the motion.
TEST(Mirror, MirroredWalkLeftPosesLikeWalkRight) {
  PCMDM_REQUIRE_SHARED(data, "data/bandai/ds1/data");
  const std::vector<std::string> styles = {"active", "angry", "childish", "feminine", "masculinity", "normal"};
  std::vector<BandaiTake> lefts, rights;
  for (const std::string& s : styles) {
    lefts.push_back(read_take(data + "/dataset-1_walk-left_" + s + "_001.bvh"));
    rights.push_back(read_take(data + "/dataset-1_walk-right_" + s + "_001.bvh"));
  }
  const Skeleton& sk = lefts[0].skeleton;
  const int J = sk.n_joints(), D = lefts[0].features.dim;
  MirrorFinder finder(sk, "bandai");
  for (const auto* takes : {&lefts, &rights})
    for (const BandaiTake& t : *takes) {
      const std::vector<float> rows = to_float(t.features);
      finder.add(rows.data(), t.features.n_frames, 2);
    }
  const Mirror mirror = finder.build();

  std::vector<Mat3> mirrored_left(size_t(J), Mat3{}), left(size_t(J), Mat3{}), right(size_t(J), Mat3{});
  auto accumulate = [&](std::vector<Mat3>& sums, const float* row) {
    for (int j = 0; j < J; ++j) {
      Rot6d d;
      for (int i = 0; i < 6; ++i) d[i] = row[3 + 6 * j + i];
      const Mat3 r = rotation_6d_to_matrix(d);
      for (int i = 0; i < 9; ++i) sums[j][i] += r[i];
    }
  };
  std::vector<float> image(static_cast<size_t>(D));
  for (const BandaiTake& t : lefts) {
    const std::vector<float> rows = to_float(t.features);
    for (int f = 0; f < t.features.n_frames; ++f) {
      mirror_frame(mirror, &rows[size_t(f) * D], image.data());
      accumulate(mirrored_left, image.data());
      accumulate(left, &rows[size_t(f) * D]);
    }
  }
  for (const BandaiTake& t : rights) {
    const std::vector<float> rows = to_float(t.features);
    for (int f = 0; f < t.features.n_frames; ++f) accumulate(right, &rows[size_t(f) * D]);
  }
  for (int j = 0; j < J; ++j) {
    const double mirrored = angle_degrees(mean_rotation(mirrored_left[j]), mean_rotation(right[j]));
    EXPECT_LT(mirrored, 20.0) << sk.names[j] << ": the mirrored walk to the left is posed unlike the walk to the right";
  }
  for (const char* name : {"Neck", "Head", "UpperLeg_L", "UpperLeg_R"}) {
    const int j = sk.index_of(name);
    EXPECT_LT(angle_degrees(mean_rotation(mirrored_left[j]), mean_rotation(right[j])),
              angle_degrees(mean_rotation(left[j]), mean_rotation(right[j])))
        << name << ": mirroring should bring the walk to the left closer to the walk to the right";
  }
}

TEST(Mirror, RefusesAnAsymmetricSkeletonAndNoData) {
  PCMDM_REQUIRE_SHARED(data, "data/bandai/ds1/data/dataset-1_walk-left_active_001.bvh");
  BandaiTake take = read_take(data);
  MirrorFinder empty(take.skeleton, "bandai");
  EXPECT_THROW(empty.build(), Error);

  Skeleton longer_left = take.skeleton;
  const int knee = longer_left.index_of("LowerLeg_L");
  longer_left.offsets[knee] = scale(longer_left.offsets[knee], 1.2);
  MirrorFinder finder(longer_left, "bandai");
  const std::vector<float> rows = to_float(take.features);
  finder.add(rows.data(), take.features.n_frames);
  try {
    finder.build();
    FAIL() << "a left leg 20 % longer than the right must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not left/right symmetric"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pcmdm
