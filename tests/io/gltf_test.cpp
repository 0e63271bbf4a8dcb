// glTF binary writer and reader: a hand-made 4-joint skeleton with a closed-form motion round
// trips; the container and the skin are what the spec asks; malformed files are BadInput; the
// Khronos validator and Blender's importer accept a real 21-joint Bandai clip.
#include "io/gltf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "io/bvh.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

// Hips -> Spine -> Head, Hips -> Leg; in centimetres, 25 fps. Joint j at frame t turns by
// axis_angle(j, t) (up to 180 degrees and past a full turn), the root travels along +Z.
Skeleton small_skeleton() {
  Skeleton s;
  s.names = {"Hips", "Spine", "Head", "Leg"};
  s.parents = {-1, 0, 1, 0};
  s.offsets = {{0, 0, 0}, {0, 20, 0}, {0, 30, 5}, {10, -45, 0}};
  s.end_sites = {{0, 0, 0}, {0, 0, 0}, {0, 12, 0}, {0, 0, 0}};
  s.has_end_site = {false, false, true, false};
  s.metres_per_unit = 0.01;
  return s;
}
Vec3 normalized_axis(int joint) {
  const Vec3 a = std::array<Vec3, 4>{Vec3{0, 1, 0}, Vec3{1, 1, 0}, Vec3{0.3, -0.2, 1}, Vec3{1, 0, 0}}[joint];
  return scale(a, 1 / norm(a));
}
Vec3 axis_angle(int joint, int t) {
  const Vec3 axis = normalized_axis(joint);
  const double angle = joint == 1 ? kPi * t / 4 : 0.4 * std::sin(0.7 * t + joint);  // Spine: 0..360+ degrees
  return {axis[0] * angle, axis[1] * angle, axis[2] * angle};
}
Motion small_motion(int frames = 10) {
  Motion m;
  m.fps = 25;
  m.resize(frames, 4);
  for (int t = 0; t < frames; ++t) {
    for (int j = 0; j < 4; ++j) m.rotation(t, j) = axis_angle_to_matrix(axis_angle(j, t));
    m.root_positions[t] = {1.5, 90 + std::sin(0.5 * t), 4.0 * t};
  }
  return m;
}

GlbContents parse(const std::string& bytes) { return parse_glb(bytes, "test.glb"); }

std::string error_of(const std::string& bytes) {
  try {
    parse(bytes);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("test.glb: ", 0), 0u) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "expected BadInput";
  return "";
}

// The GLB's two chunks, and the file put back together from them (lengths recomputed).
uint32_t u32(const std::string& s, size_t at) {
  uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}
void set_u32(std::string& s, size_t at, uint32_t v) { std::memcpy(&s[at], &v, 4); }
json json_of(const std::string& glb) { return json::parse(glb.substr(20, u32(glb, 12))); }
std::string bin_of(const std::string& glb) {
  const size_t at = 20 + u32(glb, 12);
  return glb.substr(at + 8, u32(glb, at));
}
std::string pack(const json& doc, const std::string& bin) {
  std::string text = doc.dump();
  text.resize((text.size() + 3) & ~size_t(3), ' ');
  std::string out(20, '\0');
  set_u32(out, 0, 0x46546C67);
  set_u32(out, 4, 2);
  set_u32(out, 12, uint32_t(text.size()));
  set_u32(out, 16, 0x4E4F534A);
  out += text;
  out += std::string(8, '\0');
  set_u32(out, out.size() - 8, uint32_t(bin.size()));
  set_u32(out, out.size() - 4, 0x004E4942);
  out += bin;
  set_u32(out, 8, uint32_t(out.size()));
  return out;
}
std::vector<float> floats_of(const json& doc, const std::string& bin, int accessor) {
  const json& a = doc["accessors"][accessor];
  const json& v = doc["bufferViews"][a["bufferView"].get<int>()];
  const size_t at = v.value("byteOffset", 0) + a.value("byteOffset", 0);
  const int n = a["count"].get<int>() *
                std::map<std::string, int>{{"SCALAR", 1}, {"VEC3", 3}, {"VEC4", 4}, {"MAT4", 16}}[a["type"]];
  std::vector<float> out(n);
  std::memcpy(out.data(), bin.data() + at, 4 * size_t(n));
  return out;
}

double quaternion_distance_up_to_sign(const Quat& a, const Quat& b) {
  double plus = 0, minus = 0;
  for (int k = 0; k < 4; ++k)
    plus = std::max(plus, std::abs(a[k] - b[k])), minus = std::max(minus, std::abs(a[k] + b[k]));
  return std::min(plus, minus);
}

TEST(Gltf, RoundTripGivesBackSkeletonAndMotion) {
  const Skeleton s = small_skeleton();
  const Motion m = small_motion();
  const GlbContents g = parse(format_glb(s, m));
  EXPECT_EQ(g.names, s.names);
  EXPECT_EQ(g.parents, s.parents);
  ASSERT_EQ(g.n_frames(), m.n_frames);
  ASSERT_EQ(g.rotations.size(), size_t(m.n_frames) * 4);
  // Rest translations in metres; the root's is its first-frame position.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(g.rest_translations[0][k], m.root_positions[0][k] * 0.01, 1e-9);
  for (int j = 1; j < 4; ++j)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(g.rest_translations[j][k], s.offsets[j][k] * 0.01, 1e-9);
  for (int t = 0; t < m.n_frames; ++t) {
    EXPECT_NEAR(g.times[t], t / 25.0, 1e-6);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(g.root_translations[t][k], m.root_positions[t][k] * 0.01, 1e-6);
    for (int j = 0; j < 4; ++j)
      EXPECT_LT(
          quaternion_distance_up_to_sign(g.rotations[size_t(t) * 4 + j], axis_angle_to_quaternion(axis_angle(j, t))),
          1e-5)
          << "joint " << j << " frame " << t;
  }
}

TEST(Gltf, QuaternionSignIsContinuousThroughFullTurns) {
  const GlbContents g = parse(format_glb(small_skeleton(), small_motion(20)));  // Spine turns 45 degrees a frame
  for (int t = 1; t < g.n_frames(); ++t)
    for (int j = 0; j < 4; ++j) {
      const Quat& a = g.rotations[size_t(t - 1) * 4 + j];
      const Quat& b = g.rotations[size_t(t) * 4 + j];
      EXPECT_GT(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3], 0) << "joint " << j << " frame " << t;
    }
}

TEST(Gltf, ContainerIsPaddedAndLengthsAdd) {
  const std::string glb = format_glb(small_skeleton(), small_motion());
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  EXPECT_EQ(u32(glb, 4), 2u);
  EXPECT_EQ(u32(glb, 8), glb.size());
  const uint32_t json_length = u32(glb, 12);
  EXPECT_EQ(u32(glb, 16), 0x4E4F534Au);
  EXPECT_EQ(json_length % 4, 0u);
  const size_t bin_at = 20 + json_length;
  EXPECT_EQ(u32(glb, bin_at + 4), 0x004E4942u);
  EXPECT_EQ(u32(glb, bin_at) % 4, 0u);
  EXPECT_EQ(bin_at + 8 + u32(glb, bin_at), glb.size());
  const json doc = json_of(glb);
  EXPECT_EQ(doc["asset"]["generator"], "pcmdm");
  EXPECT_EQ(doc["asset"]["version"], "2.0");
  EXPECT_EQ(doc["buffers"][0]["byteLength"], u32(glb, bin_at));
  for (const json& v : doc["bufferViews"]) EXPECT_EQ(v["byteOffset"].get<int>() % 4, 0);
}

TEST(Gltf, SkinBindsTheRestPoseAndMeshNodeIsASceneRoot) {
  const Skeleton s = small_skeleton();
  const Motion m = small_motion();
  const std::string glb = format_glb(s, m);
  const json doc = json_of(glb);
  const std::string bin = bin_of(glb);
  // Nodes: Armature, the 4 joints, Body; the scene holds Armature and Body.
  ASSERT_EQ(doc["nodes"].size(), 6u);
  EXPECT_EQ(doc["nodes"][0]["name"], "Armature");
  EXPECT_EQ(doc["nodes"][0]["children"], json::array({1}));
  EXPECT_EQ(doc["scenes"][0]["nodes"], json::array({0, 5}));
  EXPECT_EQ(doc["nodes"][5]["mesh"], 0);
  EXPECT_EQ(doc["nodes"][5]["skin"], 0);
  EXPECT_EQ(doc["skins"][0]["joints"], json::array({1, 2, 3, 4}));
  // Inverse bind matrices: translation by minus the global rest position (metres).
  const std::vector<Vec3> global = {{0.015, 0.90, 0}, {0.015, 1.10, 0}, {0.015, 1.40, 0.05}, {0.115, 0.45, 0}};
  const std::vector<float> ibm = floats_of(doc, bin, doc["skins"][0]["inverseBindMatrices"]);
  ASSERT_EQ(ibm.size(), 64u);
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(ibm[16 * j + 12 + k], -global[j][k], 1e-6) << "joint " << j;
      EXPECT_EQ(ibm[16 * j + 5 * k], 1.f);
    }
  // The time input spans frame 0 to frame 9 at 25 fps.
  const int input = doc["animations"][0]["samplers"][0]["input"];
  EXPECT_NEAR(doc["accessors"][input]["min"][0].get<double>(), 0, 1e-9);
  EXPECT_NEAR(doc["accessors"][input]["max"][0].get<double>(), 9 / 25.0, 1e-6);
  // The body: every vertex weighted fully to one joint; the Head's box runs to its End Site (12 cm).
  const json& prim = doc["meshes"][0]["primitives"][0];
  const std::vector<float> weights = floats_of(doc, bin, prim["attributes"]["WEIGHTS_0"]);
  for (size_t i = 0; i < weights.size(); i += 4)
    EXPECT_EQ(weights[i] + weights[i + 1] + weights[i + 2] + weights[i + 3], 1.f);
  const json& pos = doc["accessors"][prim["attributes"]["POSITION"].get<int>()];
  EXPECT_NEAR(pos["max"][1].get<double>(), 1.52, 0.05);  // head end site at 1.40 + 0.12 m
}

TEST(Gltf, WriterRefusesWhatGltfCannotHold) {
  Skeleton s = small_skeleton();
  Motion none = small_motion();
  none.resize(0, 4);
  EXPECT_THROW(format_glb(s, none), Error);
  Motion bad_fps = small_motion();
  bad_fps.fps = 0;
  EXPECT_THROW(format_glb(s, bad_fps), Error);
  Motion nan = small_motion();
  nan.root_positions[3][1] = std::nan("");
  EXPECT_THROW(format_glb(s, nan), Error);
  Skeleton z_up = s;
  z_up.up_axis = 2;
  EXPECT_THROW(format_glb(z_up, small_motion()), Error);
}

TEST(Gltf, TruncatedFilesAreBadInput) {
  const std::string glb = format_glb(small_skeleton(), small_motion());
  for (size_t n :
       {size_t(0), size_t(4), size_t(11), size_t(12), size_t(19), size_t(20), glb.size() / 2, glb.size() - 1})
    error_of(glb.substr(0, n));
  // Truncated with the header's length fixed up: the chunk now runs past the end.
  std::string cut = glb.substr(0, glb.size() - 8);
  set_u32(cut, 8, uint32_t(cut.size()));
  EXPECT_NE(error_of(cut).find("runs past the end"), std::string::npos);
}

TEST(Gltf, BadMagicVersionAndChunkLengthsAreBadInput) {
  const std::string glb = format_glb(small_skeleton(), small_motion());
  std::string magic = glb;
  magic[0] = 'G';
  EXPECT_NE(error_of(magic).find("magic"), std::string::npos);
  std::string version = glb;
  set_u32(version, 4, 1);
  EXPECT_NE(error_of(version).find("version"), std::string::npos);
  std::string json_length = glb;
  set_u32(json_length, 12, 0xFFFFFFF0u);
  EXPECT_NE(error_of(json_length).find("runs past the end"), std::string::npos);
  std::string odd = glb;
  set_u32(odd, 12, u32(glb, 12) - 1);
  EXPECT_NE(error_of(odd).find("multiple of 4"), std::string::npos);
  std::string not_json = glb;
  not_json[20] = '#';
  EXPECT_NE(error_of(not_json).find("not valid JSON"), std::string::npos);
}

TEST(Gltf, AccessorsOutsideTheirDataAreBadInput) {
  const std::string glb = format_glb(small_skeleton(), small_motion());
  const json doc = json_of(glb);
  const std::string bin = bin_of(glb);
  const int input = doc["animations"][0]["samplers"][0]["input"];
  const int rotation = doc["animations"][0]["samplers"][0]["output"];
  auto edited = [&](auto edit) {
    json d = doc;
    edit(d);
    return error_of(pack(d, bin));
  };
  EXPECT_NE(edited([&](json& d) { d["accessors"][input]["count"] = 11; }).find("run past bufferView"),
            std::string::npos);
  EXPECT_NE(edited([&](json& d) { d["accessors"][rotation]["byteOffset"] = 4; }).find("run past bufferView"),
            std::string::npos);
  EXPECT_NE(edited([&](json& d) { d["accessors"][input]["count"] = 0; }).find("count"), std::string::npos);
  EXPECT_NE(edited([&](json& d) { d["accessors"][input]["bufferView"] = 999; }).find("not in \"bufferViews\""),
            std::string::npos);
  EXPECT_NE(edited([&](json& d) {
              d["bufferViews"][d["accessors"][input]["bufferView"].get<int>()]["byteOffset"] = bin.size() - 4;
            }).find("runs past the buffer"),
            std::string::npos);
  EXPECT_NE(edited([&](json& d) { d["accessors"][rotation]["componentType"] = 5123; }).find("FLOAT"),
            std::string::npos);
  EXPECT_NE(edited([&](json& d) { d["accessors"][rotation]["type"] = "VEC3"; }).find("VEC4"), std::string::npos);
  EXPECT_NE(edited([&](json& d) { d["buffers"][0]["byteLength"] = bin.size() + 4; }).find("BIN chunk"),
            std::string::npos);
  EXPECT_NE(edited([&](json& d) { d["accessors"][input]["count"] = -1; }).find("count"), std::string::npos);
  EXPECT_NE(edited([&](json& d) { d["accessors"][input]["count"] = 2.5; }).find("integer"), std::string::npos);
}

TEST(Gltf, AliasedAccessorsCannotAskForMoreThanTheFileHolds) {
  const std::string glb = format_glb(small_skeleton(), small_motion());
  const json doc = json_of(glb);
  const std::string bin = bin_of(glb);
  const int input = doc["animations"][0]["samplers"][0]["input"];
  const int rotation = doc["animations"][0]["samplers"][0]["output"];
  // A BIN of the times (40 bytes) and one joint's rotations (160 bytes), read by all 4 joints.
  json d = doc;
  const auto view_of = [&](int accessor) {
    return doc["bufferViews"][doc["accessors"][accessor]["bufferView"].get<int>()];
  };
  const std::string small_bin =
      bin.substr(view_of(input)["byteOffset"], 40) + bin.substr(view_of(rotation)["byteOffset"], 160);
  d["buffers"][0]["byteLength"] = 200;
  d["bufferViews"] = {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 40}},
                      {{"buffer", 0}, {"byteOffset", 40}, {"byteLength", 160}}};
  d["accessors"] = {{{"bufferView", 0}, {"componentType", 5126}, {"count", 10}, {"type", "SCALAR"}},
                    {{"bufferView", 1}, {"componentType", 5126}, {"count", 10}, {"type", "VEC4"}}};
  d["animations"][0]["channels"].erase(4);  // the root's translation
  for (json& s : d["animations"][0]["samplers"]) s["input"] = 0, s["output"] = 1;
  EXPECT_NE(error_of(pack(d, small_bin)).find("more data than the BIN chunk"), std::string::npos);
  // Two channels for one joint.
  d = doc;
  d["animations"][0]["channels"].push_back(d["animations"][0]["channels"][1]);
  EXPECT_NE(error_of(pack(d, bin)).find("a second rotation channel"), std::string::npos);
}

TEST(Gltf, HierarchiesAndAnimationsOutsideWhatTheWriterWritesAreBadInput) {
  const std::string glb = format_glb(small_skeleton(), small_motion());
  const json doc = json_of(glb);
  const std::string bin = bin_of(glb);
  auto edited = [&](auto edit) {
    json d = doc;
    edit(d);
    return error_of(pack(d, bin));
  };
  EXPECT_NE(edited([](json& d) { d["nodes"][3]["children"] = json::array({1}); }).find("more than one parent"),
            std::string::npos);
  EXPECT_NE(edited([](json& d) {
              d["nodes"][0].erase("children");
              d["nodes"][3]["children"] = json::array({1});
            }).find("cycle"),
            std::string::npos);
  EXPECT_NE(edited([](json& d) { d["nodes"][2]["children"] = json::array({2}); }).find("its own child"),
            std::string::npos);
  EXPECT_NE(edited([](json& d) {
              d["skins"][0]["joints"] = json::array({1, 3, 2, 4});
            }).find("comes after"),
            std::string::npos);
  EXPECT_NE(edited([](json& d) { d["nodes"][2]["name"] = "Hips"; }).find("appears twice"), std::string::npos);
  EXPECT_NE(edited([](json& d) { d["nodes"][2]["scale"] = {1, 2, 1}; }).find("scale"), std::string::npos);
  EXPECT_NE(edited([](json& d) { d["nodes"][2]["translation"] = {0, 1e9, 0}; }).find("1000 km"), std::string::npos);
  EXPECT_NE(edited([](json& d) { d["animations"][0]["samplers"][1]["interpolation"] = "STEP"; }).find("LINEAR"),
            std::string::npos);
  EXPECT_NE(edited([](json& d) { d["animations"][0]["channels"].erase(2); }).find("no rotation channel"),
            std::string::npos);
  EXPECT_NE(
      edited([](json& d) { d["animations"][0]["channels"][4]["target"]["node"] = 2; }).find("other than the root"),
      std::string::npos);
  EXPECT_NE(
      edited([](json& d) { d["animations"][0]["channels"][0]["target"]["path"] = "scale"; }).find("not supported"),
      std::string::npos);
  EXPECT_NE(edited([](json& d) { d.erase("animations"); }).find("animations"), std::string::npos);
  EXPECT_NE(edited([](json& d) { d["buffers"][0]["uri"] = "x.bin"; }).find("external"), std::string::npos);
}

// A real Bandai clip, 21 joints, 60 frames at 30 fps, written to dir/clip.glb; "" when absent.
std::string bandai_glb(const std::string& dir, BvhClip& clip) {
  const std::string shared = testing::shared_dir();
  const std::string src = shared + "/data/bandai/ds2/data/dataset-2_wave-left-hand_elderly_001.bvh";
  if (shared.empty() || !file_exists(src)) return "";
  clip = read_bvh(src);
  clip.motion = clip.motion.slice(0, std::min(60, clip.motion.n_frames));
  const std::string path = dir + "/clip.glb";
  write_glb(path, clip.skeleton, clip.motion);
  return path;
}

TEST(Gltf, KhronosValidatorReportsNoErrors) {
  const std::string script = std::string(PCMDM_SOURCE_DIR) + "/tests/io/validate_gltf.mjs";
  if (std::system("command -v node > /dev/null 2>&1") != 0) GTEST_SKIP() << "node is not on PATH";
  if (!file_exists(std::string(PCMDM_SOURCE_DIR) + "/web/node_modules/gltf-validator/package.json"))
    GTEST_SKIP() << "gltf-validator is not installed (cd web && npm ci)";
  const std::string dir = testing::make_temp_dir("gltf-validator");
  std::vector<std::string> files = {dir + "/small.glb"};
  write_glb(files[0], small_skeleton(), small_motion());
  BvhClip clip;
  const std::string bandai = bandai_glb(dir, clip);
  if (!bandai.empty()) files.push_back(bandai);
  for (const std::string& f : files) {
    const std::string out = testing::run_command("node '" + script + "' '" + f + "' 2>&1");
    json report;
    ASSERT_NO_THROW(report = json::parse(out)) << out;
    EXPECT_EQ(report["numErrors"], 0) << f << ": " << out;
    EXPECT_EQ(report["numWarnings"], 0) << f << ": " << out;
  }
  std::filesystem::remove_all(dir);
  if (bandai.empty())
    GTEST_SKIP() << "checked the small skeleton only: Bandai data not found under ../shared/data/bandai";
}

TEST(Gltf, BlenderImportsEveryJointAsABoneOverTheFullFrameRange) {
  if (!testing::blender_on_path()) GTEST_SKIP() << "blender is not on PATH (apt-get install blender)";
  const std::string dir = testing::make_temp_dir("gltf-blender");
  BvhClip clip;
  const std::string glb = bandai_glb(dir, clip);
  if (glb.empty()) GTEST_SKIP() << "Bandai data not found under ../shared/data/bandai";
  const testing::BlenderImport imported = testing::blender_import_gltf(glb, clip.motion.fps, dir);
  ASSERT_EQ(imported.bones, clip.skeleton.n_joints()) << imported.output;
  EXPECT_EQ(imported.bones, 21);
  // The importer keys time t at frame t * fps: frames 0 .. 59.
  EXPECT_EQ(imported.action_first, 0);
  EXPECT_EQ(imported.action_last - imported.action_first + 1, clip.motion.n_frames);
  EXPECT_NEAR(imported.fps, 30.0, 1e-6);
  // Bone heads are our forward kinematics, in metres, Y up turned Z up: (x, y, z) -> (x, -z, y).
  const std::vector<Vec3> p = forward_kinematics(clip.skeleton, clip.motion);
  const int J = clip.skeleton.n_joints();
  const double m = clip.skeleton.metres_per_unit;
  for (auto [frame, t] :
       {std::pair{imported.action_first, 0}, std::pair{imported.action_last, clip.motion.n_frames - 1}}) {
    for (int j = 0; j < J; ++j) {
      auto it = imported.heads.find({frame, clip.skeleton.names[j]});
      ASSERT_NE(it, imported.heads.end()) << clip.skeleton.names[j] << "\n" << imported.output;
      const Vec3& q = p[size_t(t) * J + j];
      EXPECT_NEAR(it->second[0], q[0] * m, 1e-4) << clip.skeleton.names[j] << " frame " << t;
      EXPECT_NEAR(it->second[1], -q[2] * m, 1e-4) << clip.skeleton.names[j] << " frame " << t;
      EXPECT_NEAR(it->second[2], q[1] * m, 1e-4) << clip.skeleton.names[j] << " frame " << t;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pcmdm
