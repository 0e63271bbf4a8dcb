// BVH reader/writer: hand-written CMU-layout files with closed-form answers, a real Bandai clip,
// round trips, and every kind of malformed input.
#include "io/bvh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

// CMU layout: 6 channels on the root (ZYX rotation order as in the CMU files), 3 elsewhere.
const char* kCmu = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  JOINT LeftUpLeg
  {
    OFFSET 10 0 0
    CHANNELS 3 Zrotation Yrotation Xrotation
    JOINT LeftLeg
    {
      OFFSET 0 -40 0
      CHANNELS 3 Zrotation Yrotation Xrotation
      End Site
      {
        OFFSET 0 -5 0
      }
    }
  }
  JOINT Spine
  {
    OFFSET 0 12 0
    CHANNELS 3 Zrotation Yrotation Xrotation
  }
}
MOTION
Frames: 3
Frame Time: 0.00833333
1 90 2 0 0 90 0 0 0 0 0 0 0 0 0
1.5 91 2.5 0 90 0 0 0 0 0 0 0 90 0 0
2 92 3 10 20 30 -40 50 -60 70 -80 90 15 -25 35
)";

BvhClip parse(const std::string& text, const BvhReadOptions& opt = {}) { return parse_bvh(text, "test.bvh", opt); }

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    return e.what();
  }
  ADD_FAILURE() << "expected BadInput";
  return "";
}

void expect_matrix(const Mat3& got, const Mat3& want, double tol) {
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(got[k], want[k], tol) << "entry " << k;
}

void expect_same_motion(const BvhClip& a, const BvhClip& b) {
  ASSERT_EQ(a.skeleton.names, b.skeleton.names);
  ASSERT_EQ(a.skeleton.parents, b.skeleton.parents);
  ASSERT_EQ(a.motion.n_frames, b.motion.n_frames);
  ASSERT_EQ(a.motion.n_joints, b.motion.n_joints);
  EXPECT_NEAR(a.motion.fps, b.motion.fps, 1e-9);
  for (int j = 1; j < a.skeleton.n_joints(); ++j)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.skeleton.offsets[j][k], b.skeleton.offsets[j][k], 1e-6);
  for (size_t i = 0; i < a.motion.rotations.size(); ++i)
    for (int k = 0; k < 9; ++k)
      ASSERT_NEAR(a.motion.rotations[i][k], b.motion.rotations[i][k], 1e-6) << "rotation " << i;
  for (int t = 0; t < a.motion.n_frames; ++t)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(a.motion.root_positions[t][k], b.motion.root_positions[t][k], 1e-6);
  const auto pa = forward_kinematics(a.skeleton, a.motion), pb = forward_kinematics(b.skeleton, b.motion);
  for (size_t i = 0; i < pa.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(pa[i][k], pb[i][k], 1e-4) << "joint position " << i;
}

TEST(Bvh, CmuLayoutGivesHierarchyChannelsAndFrameRate) {
  const BvhClip c = parse(kCmu);
  EXPECT_EQ(c.skeleton.names, (std::vector<std::string>{"Hips", "LeftUpLeg", "LeftLeg", "Spine"}));
  EXPECT_EQ(c.skeleton.parents, (std::vector<int>{-1, 0, 1, 0}));
  EXPECT_EQ(c.skeleton.offsets[2], (Vec3{0, -40, 0}));
  EXPECT_TRUE(c.skeleton.has_end_site[2]);
  EXPECT_FALSE(c.skeleton.has_end_site[3]);
  EXPECT_EQ(c.skeleton.end_sites[2], (Vec3{0, -5, 0}));
  EXPECT_EQ(c.skeleton.up_axis, 1);
  EXPECT_DOUBLE_EQ(c.skeleton.metres_per_unit, 0.01);
  EXPECT_EQ(c.motion.n_frames, 3);
  EXPECT_EQ(c.motion.n_joints, 4);
  EXPECT_DOUBLE_EQ(c.motion.fps, 120.0);  // 0.00833333 s snaps to 120 fps
  EXPECT_EQ(c.motion.root_positions[1], (Vec3{1.5, 91, 2.5}));
}

TEST(Bvh, RotationChannelsComposeInChannelOrder) {
  const BvhClip c = parse(kCmu);
  // Frame 0: root Xrotation 90 -> R_x(90) maps y to z.
  expect_matrix(c.motion.rotation(0, 0), {1, 0, 0, 0, 0, -1, 0, 1, 0}, 1e-12);
  // Frame 1: root Yrotation 90; Spine Zrotation 90.
  expect_matrix(c.motion.rotation(1, 0), {0, 0, 1, 0, 1, 0, -1, 0, 0}, 1e-12);
  expect_matrix(c.motion.rotation(1, 3), {0, -1, 0, 1, 0, 0, 0, 0, 1}, 1e-12);
  // Frame 2: "Z Y X" channels mean R = Rz(10) Ry(20) Rx(30) (intrinsic, channel order).
  const double z = 10 * M_PI / 180, y = 20 * M_PI / 180, x = 30 * M_PI / 180;
  const double cz = std::cos(z), sz = std::sin(z), cy = std::cos(y), sy = std::sin(y), cx = std::cos(x),
               sx = std::sin(x);
  const Mat3 want{cz * cy,
                  cz * sy * sx - sz * cx,
                  cz * sy * cx + sz * sx,
                  sz * cy,
                  sz * sy * sx + cz * cx,
                  sz * sy * cx - cz * sx,
                  -sy,
                  cy * sx,
                  cy * cx};
  expect_matrix(c.motion.rotation(2, 0), want, 1e-12);
}

TEST(Bvh, ForwardKinematicsOfHandWrittenPose) {
  const BvhClip c = parse(kCmu);
  const auto p = forward_kinematics(c.skeleton, c.motion);
  // Frame 0: root at (1, 90, 2) rotated R_x(90): the hip offset (10,0,0) stays, the knee offset
  // (0,-40,0) turns into (0,0,-40).
  EXPECT_NEAR(p[1][0], 11, 1e-9);
  EXPECT_NEAR(p[2][1], 90, 1e-9);
  EXPECT_NEAR(p[2][2], 2 - 40, 1e-9);
  // Spine (0,12,0) -> (0,0,12).
  EXPECT_NEAR(p[3][2], 14, 1e-9);
}

TEST(Bvh, CmuLayoutRoundTripsThroughWriter) {
  const BvhClip a = parse(kCmu);
  const std::string text = format_bvh(a.skeleton, a.motion);
  const BvhClip b = parse(text);
  expect_same_motion(a, b);
  EXPECT_TRUE(b.skeleton.has_end_site[2]);
  EXPECT_NE(text.find("CHANNELS 3 Zrotation Xrotation Yrotation"), std::string::npos);
  // Another rotation order gives the same motion.
  expect_same_motion(a, parse(format_bvh(a.skeleton, a.motion, "YXZ")));
}

TEST(Bvh, CrlfTabsAndExtraWhitespaceParseTheSame) {
  std::string messy;
  for (char ch : std::string(kCmu)) {
    if (ch == '\n')
      messy += "  \t\r\n";
    else if (ch == ' ')
      messy += " \t ";
    else
      messy += ch;
  }
  messy = "\n\n  " + messy + "\r\n\r\n";
  expect_same_motion(parse(kCmu), parse(messy));
  // Old Mac line ends, and braces on the joint line.
  std::string cr = kCmu;
  for (char& ch : cr)
    if (ch == '\n') ch = '\r';
  expect_same_motion(parse(kCmu), parse(cr));
}

TEST(Bvh, BracesOnTheJointLineAndAttachedFrameCount) {
  const std::string compact = R"(HIERARCHY
ROOT Root {
OFFSET 0 0 0
CHANNELS 3 Xposition Yposition Zposition
JOINT Left Arm { OFFSET 1 2 3 CHANNELS 1 Yrotation End Site { OFFSET 0 1 0 } }
}
MOTION
Frames:2
Frame Time: 0.5
1 2 3 90
4 5 6 0
)";
  const BvhClip c = parse(compact);
  EXPECT_EQ(c.skeleton.names[1], "Left Arm");
  EXPECT_DOUBLE_EQ(c.motion.fps, 2.0);
  expect_matrix(c.motion.rotation(0, 1), {0, 0, 1, 0, 1, 0, -1, 0, 0}, 1e-12);
  expect_matrix(c.motion.rotation(1, 0), identity3(), 0);
}

TEST(Bvh, StaticRootIsCollapsedOnlyWhenAllItsChannelsAreZero) {
  const std::string with_static_root = R"(HIERARCHY
ROOT joint_Root
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Hips
  {
    OFFSET 5 90 -400
    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
    JOINT Spine
    {
      OFFSET 15 0 0
      CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.0333333
0 0 0 0 -0 0 1 93 -9 90 0 0 15 0 0 0 0 0
0 0 0 0 0 0 2 94 -8 0 0 0 15 0 0 0 0 30
)";
  const BvhClip c = parse(with_static_root);
  EXPECT_EQ(c.skeleton.names, (std::vector<std::string>{"Hips", "Spine"}));
  EXPECT_EQ(c.skeleton.parents, (std::vector<int>{-1, 0}));
  EXPECT_EQ(c.motion.root_positions[0], (Vec3{1, 93, -9}));
  EXPECT_EQ(c.motion.root_positions[1], (Vec3{2, 94, -8}));
  EXPECT_DOUBLE_EQ(c.motion.fps, 30.0);
  expect_matrix(c.motion.rotation(0, 0), {0, -1, 0, 1, 0, 0, 0, 0, 1}, 1e-12);
  // Position channels of a non-root joint become its offset.
  EXPECT_EQ(c.skeleton.offsets[1], (Vec3{15, 0, 0}));

  BvhReadOptions keep;
  keep.collapse_static_root = false;
  EXPECT_EQ(parse(with_static_root, keep).skeleton.n_joints(), 3);

  std::string moving = with_static_root;
  moving.replace(moving.find("0 0 0 0 0 0 2 94"), 11, "0 0 0 0 0 1");  // root rotates on frame 1
  EXPECT_EQ(parse(moving).skeleton.n_joints(), 3);
}

TEST(Bvh, MovingRootCollapsesIntoItsChildWhenAsked) {
  const std::string text = R"(HIERARCHY
ROOT joint_Root
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Hips
  {
    OFFSET 0 0 0
    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
    JOINT Spine
    {
      OFFSET 0 10 0
      CHANNELS 3 Zrotation Xrotation Yrotation
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.0333333
0 0 10 0 0 0 2 94 -8 0 0 0 0 0 0
0 0 20 0 0 90 1 90 0 90 0 0 0 0 0
)";
  const BvhClip kept = parse(text);
  EXPECT_EQ(kept.skeleton.n_joints(), 3);
  BvhReadOptions opt;
  opt.collapse_moving_root = true;
  const BvhClip c = parse(text, opt);
  ASSERT_EQ(c.skeleton.n_joints(), 2);
  EXPECT_EQ(c.skeleton.names[0], "Hips");
  // Frame 0: the root only translates: (0,0,10) + (2,94,-8).
  EXPECT_EQ(c.motion.root_positions[0], (Vec3{2, 94, 2}));
  // Frame 1: the root turns R_y(90) (x -> -z) and sits at (0,0,20); Hips at (1,90,0) locally
  // lands at (0, 90, 19), and its orientation is R_y(90) R_z(90).
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.motion.root_positions[1][k], (Vec3{0, 90, 19})[k], 1e-12);
  expect_matrix(c.motion.rotation(1, 0), matmul(Mat3{0, 0, 1, 0, 1, 0, -1, 0, 0}, Mat3{0, -1, 0, 1, 0, 0, 0, 0, 1}),
                1e-12);
  // Kept, Hips' moving position channels are not representable (its offset is its first frame's
  // position), so the two skeletons agree on frame 0 only.
  const auto a = forward_kinematics(kept.skeleton, kept.motion), b = forward_kinematics(c.skeleton, c.motion);
  for (int j = 0; j < 2; ++j)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(b[size_t(j)][k], a[size_t(j) + 1][k], 1e-9);
  // Spine on frame 1: (0, 10, 0) from Hips, turned by R_z(90) to (-10, 0, 0), then R_y(90) to (0, 0, 10).
  const Vec3 spine = sub(b[3], b[2]);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(spine[k], (Vec3{0, 0, 10})[k], 1e-9);
}

std::string bandai_clip_path() {
  const std::string shared = testing::shared_dir();
  if (shared.empty()) return "";
  const std::string p = shared + "/data/bandai/ds1/data/dataset-1_bow_active_001.bvh";
  return file_exists(p) ? p : "";
}

TEST(Bvh, BandaiClipHasHipsAsRootAfterCollapse) {
  const std::string path = bandai_clip_path();
  if (path.empty()) GTEST_SKIP() << "Bandai data not found under ../shared/data/bandai";
  const BvhClip c = read_bvh(path);
  EXPECT_EQ(c.skeleton.n_joints(), 21);
  EXPECT_EQ(c.skeleton.names[0], "Hips");
  EXPECT_EQ(c.skeleton.names[1], "Spine");
  EXPECT_EQ(c.motion.n_frames, 128);
  EXPECT_DOUBLE_EQ(c.motion.fps, 30.0);
  // The first frame line: joint_Root's six zeros, then Hips "-0.53398 93.523 -9.02016 ...".
  EXPECT_EQ(c.motion.root_positions[0], (Vec3{-0.53398, 93.523, -9.02016}));
  EXPECT_EQ(c.skeleton.offsets[1], (Vec3{15.7357, 5.1072e-06, -5.51765e-07}));
  BvhReadOptions keep;
  keep.collapse_static_root = false;
  EXPECT_EQ(read_bvh(path, keep).skeleton.n_joints(), 22);
}

TEST(Bvh, BandaiClipRoundTripsThroughFile) {
  const std::string path = bandai_clip_path();
  if (path.empty()) GTEST_SKIP() << "Bandai data not found under ../shared/data/bandai";
  const BvhClip a = read_bvh(path);
  const std::string out = testing::make_temp_dir("bvh") + "/roundtrip.bvh";
  write_bvh(out, a.skeleton, a.motion);
  const BvhClip b = read_bvh(out);
  expect_same_motion(a, b);
  EXPECT_EQ(b.skeleton.n_joints(), 21);
  std::filesystem::remove(out);
}

TEST(Bvh, ChainOf1024JointsParsesWithoutRecursionAnd1025IsRefused) {
  auto chain = [](int n) {
    std::string s = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    for (int j = 1; j < n; ++j)
      s += "JOINT j" + std::to_string(j) + "\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    s += std::string(size_t(n), '}') + "\nMOTION\nFrames: 1\nFrame Time: 0.1\n";
    for (int j = 0; j < n; ++j) s += "0 0 0 ";
    return s + "\n";
  };
  BvhReadOptions keep;
  keep.collapse_static_root = false;  // the chain's root is static
  EXPECT_EQ(parse(chain(1024), keep).skeleton.n_joints(), 1024);
  EXPECT_EQ(parse(chain(1024)).skeleton.n_joints(), 1023);
  EXPECT_NE(error_of(chain(1025)).find("more than 1024 joints"), std::string::npos);
}

TEST(Bvh, MalformedInputsGiveBadInputNamingFileAndLine) {
  const std::string good = kCmu;
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  struct Case {
    std::string text;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"", "empty file"},
      {"MOTION\n", "line 1: expected HIERARCHY"},
      {good.substr(0, good.find("JOINT Spine")), "unexpected end of file"},
      {good.substr(0, good.size() - 20), "line 31: expected 15 channel values, found 9"},
      {good.substr(0, good.rfind("2 92")), "truncated: Frames declares 3 frames, file has 2"},
      {good + "1 2 3 4 5 6 7 8 9 10 11 12 13 14 15\n", "line 32: more frame lines than the 3 declared"},
      {replaced("1.5 91 2.5", "1.5 91"), "line 30: expected 15 channel values, found 14"},
      {replaced("1.5 91 2.5", "1.5 91 2.5 7"), "line 30: expected 15 channel values, found 16"},
      {replaced("1.5 91", "1.5 abc"), "line 30: value 2 is not a number: 'abc'"},
      {replaced("1.5 91", "1.5 1e400"), "not a number"},
      {replaced("1.5 91", "1.5 nan"), "line 30: value 2 is not finite"},
      {replaced("1.5 91", "1.5 -inf"), "not finite"},
      {replaced("1.5 91", "1.5 9,1"), "not a number"},
      {replaced("Frames: 3", "Frames: 0"), "Frames must be an integer"},
      {replaced("Frames: 3", "Frames: 20000000"), "Frames must be an integer"},
      {replaced("Frames: 3", "Frames: 2.5"), "Frames must be an integer"},
      {replaced("Frames: 3", "Frames: -1"), "Frames must be an integer"},
      {replaced("Frames: 3", "Frame: 3"), "expected 'Frames:'"},
      {replaced("Frame Time: 0.00833333", "Frame Time: 0"), "Frame Time must be a positive"},
      {replaced("Frame Time: 0.00833333", "Frame Time: -0.1"), "Frame Time must be a positive"},
      {replaced("Frame Time: 0.00833333", "Frame Time: nan"), "Frame Time must be a positive"},
      {replaced("Frame Time: 0.00833333", "Frame Time: 0.1 0.2"), "after Frame Time"},
      {replaced("CHANNELS 3 Zrotation Yrotation Xrotation", "CHANNELS 3 Zrotation Yrotation Wrotation"),
       "line 9: unknown channel 'Wrotation'"},
      {replaced("CHANNELS 3 Zrotation Yrotation Xrotation", "CHANNELS 3 Zrotation Zrotation Xrotation"),
       "duplicate channel"},
      {replaced("CHANNELS 3 Zrotation Yrotation Xrotation", "CHANNELS 7 Zrotation Yrotation Xrotation"),
       "CHANNELS count must be an integer 0..6"},
      {replaced("OFFSET 10 0 0", "OFFSET 10 0 zero"), "line 8: expected a number for OFFSET"},
      {replaced("OFFSET 10 0 0", "OFFSET 10 0 inf"), "OFFSET is not finite"},
      {replaced("    OFFSET 10 0 0\n", ""), "joint 'LeftUpLeg' has no OFFSET"},
      {replaced("OFFSET 0 -5 0", ""), "End Site without OFFSET"},
      {replaced("JOINT Spine", "JOINT LeftLeg"), "appears twice"},
      {replaced("JOINT Spine", "JOINT"), "missing joint name"},
      {replaced("JOINT Spine", "BONE Spine"), "unexpected 'BONE'"},
      {replaced("MOTION", "ROOT Other\n{\n}\nMOTION"), "more than one ROOT"},
      {replaced("MOTION", "STUFF"), "expected MOTION after the hierarchy"},
      {replaced("End Site", "End Zone"), "expected 'End Site'"},
      {"HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 0\n}\nMOTION\nFrames: 1\nFrame Time: 1\n\n",
       "no joint has CHANNELS"},
      {"HIERARCHY\nROOT " + std::string(2000, 'a') + "\n", "longer than 1024"},
      {replaced("1.5 91 2.5", "1.5 91 2.5" + std::string(5u << 20, ' ')), "line 30: line longer than 4 MiB"},
      {std::string("HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n") +
           "JOINT b\n{\nOFFSET 0 0 0\nCHANNELS 0\n}\n}\nMOTION\nFrames: 9000000\nFrame Time: 1\n0\n",
       "more than a file of"},
  };
  for (const Case& c : cases) {
    const std::string msg = error_of(c.text);
    EXPECT_EQ(msg.rfind("test.bvh: ", 0), 0u) << msg;
    EXPECT_NE(msg.find(c.message), std::string::npos) << "got: " << msg << "\nwanted: " << c.message;
  }
}

TEST(Bvh, MissingFileIsBadInput) {
  try {
    read_bvh("/nonexistent/walk.bvh");
    FAIL() << "expected BadInput";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/walk.bvh"), std::string::npos);
  }
}

// A cheap in-test fuzzer: thousands of random byte edits of a valid file either parse or throw
// pcmdm::Error; nothing else (no crash, no std::bad_alloc, no other exception).
TEST(Bvh, RandomEditsParseOrThrowBadInput) {
  std::mt19937 rng(12345);
  const std::string good = kCmu;
  const std::string alphabet = "{}\n\r\t -.0123456789eE+abcXYZ:JOINTEndSiteOFFSETCHANNELSMOTIONFramesTimenaninf";
  int parsed = 0;
  for (int iter = 0; iter < 3000; ++iter) {
    std::string s = good;
    const int edits = 1 + int(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const size_t at = rng() % (s.size() + 1);
      switch (rng() % 3) {
        case 0:
          if (at < s.size()) s.erase(at, 1 + rng() % 8);
          break;
        case 1:
          s.insert(at, 1, alphabet[rng() % alphabet.size()]);
          break;
        default:
          if (at < s.size()) s[at] = static_cast<char>(rng() % 256);
          break;
      }
    }
    try {
      const BvhClip c = parse(s);
      EXPECT_EQ(c.motion.rotations.size(), size_t(c.motion.n_frames) * c.skeleton.n_joints());
      ++parsed;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput) << e.what();
    }
  }
  EXPECT_GT(parsed, 0);
}

TEST(Bvh, WriterRefusesInconsistentInput) {
  BvhClip c = parse(kCmu);
  Motion m = c.motion;
  m.n_joints = 3;
  EXPECT_THROW(format_bvh(c.skeleton, m), Error);
  EXPECT_THROW(format_bvh(c.skeleton, c.motion, "XXY"), Error);
  Motion bad = c.motion;
  bad.root_positions[1][0] = std::nan("");
  EXPECT_THROW(format_bvh(c.skeleton, bad), Error);
}

}  // namespace
}  // namespace pcmdm
