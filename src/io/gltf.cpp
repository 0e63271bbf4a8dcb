// glTF 2.0 binary: the 12-byte header ("glTF", version 2, total length), a JSON chunk (padded
// with spaces to 4 bytes) and a BIN chunk (padded with zeros) holding every accessor's data,
// little-endian. The reader is written to be fuzz-safe: every index and byte range is checked
// against the bytes present, and all failures are BadInput naming the file.
#include "io/gltf.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <string_view>
#include <type_traits>

#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {

namespace {

constexpr uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr uint32_t kBinChunk = 0x004E4942;   // "BIN\0"
constexpr int kUnsignedShort = 5123, kUnsignedInt = 5125, kFloat = 5126;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr int kMaxJoints = 65535;   // JOINTS_0 is UNSIGNED_SHORT
constexpr double kMaxMetres = 1e6;  // the reader's bound on a translation, so sums stay finite
constexpr double kMinBoneMetres = 1e-4;

void put_u32(std::string& out, uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xFF));
}
void put(std::string& out, float f) {
  uint32_t v;
  std::memcpy(&v, &f, 4);
  put_u32(out, v);
}
void put(std::string& out, uint16_t v) {
  out.push_back(static_cast<char>(v & 0xFF));
  out.push_back(static_cast<char>(v >> 8));
}
void put(std::string& out, uint32_t v) { put_u32(out, v); }
uint32_t get_u32(const std::string& in, size_t at) {
  uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= uint32_t(static_cast<unsigned char>(in[at + k])) << (8 * k);
  return v;
}
float get_f32(const std::string& in, size_t at) {
  const uint32_t v = get_u32(in, at);
  float f;
  std::memcpy(&f, &v, 4);
  return f;
}
void pad(std::string& s, char with) { s.resize((s.size() + 3) & ~size_t(3), with); }

Vec3 normalized(const Vec3& v) { return scale(v, 1.0 / norm(v)); }

// Matrix -> unit quaternion (w, x, y, z) by Shepperd's method: the largest of 4w^2, 4x^2, 4y^2,
// 4z^2 (they sum to 4, so it is >= 1) is taken from the diagonal and the rest from sums and
// differences of off-diagonal entries, which stays exact near 180 degrees (where rotation.h's
// copysign form can lose the relative signs of x, y, z).
Quat rotation_quaternion(const Mat3& m) {
  const double t = m[0] + m[4] + m[8];
  Quat q;
  if (t >= m[0] && t >= m[4] && t >= m[8]) {
    const double s = 2 * std::sqrt(1 + t);
    q = {s / 4, (m[7] - m[5]) / s, (m[2] - m[6]) / s, (m[3] - m[1]) / s};
  } else if (m[0] >= m[4] && m[0] >= m[8]) {
    const double s = 2 * std::sqrt(1 + m[0] - m[4] - m[8]);
    q = {(m[7] - m[5]) / s, s / 4, (m[1] + m[3]) / s, (m[2] + m[6]) / s};
  } else if (m[4] >= m[8]) {
    const double s = 2 * std::sqrt(1 - m[0] + m[4] - m[8]);
    q = {(m[2] - m[6]) / s, (m[1] + m[3]) / s, s / 4, (m[5] + m[7]) / s};
  } else {
    const double s = 2 * std::sqrt(1 - m[0] - m[4] + m[8]);
    q = {(m[3] - m[1]) / s, (m[2] + m[6]) / s, (m[5] + m[7]) / s, s / 4};
  }
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= n;
  return q;
}

// ---------------------------------------------------------------------------------------------
// Writer

using ojson = nlohmann::ordered_json;

// The BIN chunk being built, with the bufferViews and accessors that describe it (one view per
// accessor, each 4-byte aligned and tightly packed).
class BinBuilder {
 public:
  template <typename T>
  int accessor(const std::vector<T>& data, int component_type, const char* type, int components, int target = 0,
               bool bounds = false) {
    ojson view = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", data.size() * sizeof(T)}};
    if (target) view["target"] = target;
    for (const T& v : data) {
      if constexpr (std::is_same_v<T, float>)
        check_input(std::isfinite(v), "glTF writer", "values exceed single precision");
      put(bin_, v);
    }
    pad(bin_, '\0');
    views_.push_back(view);
    ojson a = {{"bufferView", views_.size() - 1},
               {"componentType", component_type},
               {"count", data.size() / components},
               {"type", type}};
    if (bounds) {  // exact float bounds of the data, as the validator compares them
      ojson lo = ojson::array(), hi = ojson::array();
      for (int c = 0; c < components; ++c) {
        T mn = data[c], mx = data[c];
        for (size_t i = c; i < data.size(); i += components) mn = std::min(mn, data[i]), mx = std::max(mx, data[i]);
        lo.push_back(double(mn));
        hi.push_back(double(mx));
      }
      a["min"] = lo;
      a["max"] = hi;
    }
    accessors_.push_back(a);
    return static_cast<int>(accessors_.size()) - 1;
  }
  const std::string& bin() const { return bin_; }
  const ojson& views() const { return views_; }
  const ojson& accessors() const { return accessors_; }

 private:
  std::string bin_;
  ojson views_ = ojson::array(), accessors_ = ojson::array();
};

// The figure: boxes in the rest pose, flat-shaded (4 vertices per face), each weighted to a joint.
struct Body {
  std::vector<float> positions, normals, weights;
  std::vector<uint16_t> joints;
  std::vector<uint32_t> indices;

  // Face centred at c with normal u x v (unit), spanning c +- u +- v, counter-clockwise seen from outside.
  void face(const Vec3& c, const Vec3& u, const Vec3& v, int joint) {
    const Vec3 n = normalized(cross(u, v));
    const uint32_t first = static_cast<uint32_t>(positions.size() / 3);
    static const int corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& [a, b] : corners) {
      const Vec3 p = add(c, add(scale(u, a), scale(v, b)));
      for (int k = 0; k < 3; ++k) positions.push_back(float(p[k])), normals.push_back(float(n[k]));
      joints.insert(joints.end(), {uint16_t(joint), 0, 0, 0});
      weights.insert(weights.end(), {1.f, 0.f, 0.f, 0.f});
    }
    indices.insert(indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
  }
  // Box centred at c with half-extents along the right-handed unit axes e0, e1, e2.
  void box(const Vec3& c, const std::array<Vec3, 3>& e, const Vec3& half, int joint) {
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;  // e_j x e_k = e_i
      face(add(c, scale(e[i], half[i])), scale(e[j], half[j]), scale(e[k], half[k]), joint);
      face(sub(c, scale(e[i], half[i])), scale(e[k], half[k]), scale(e[j], half[j]), joint);
    }
  }
  // A bone from a to b (metres), as wide as a tenth of its length within [2 mm, 4 cm]; returns its
  // half-width, or 0 when it is too short to draw.
  double bone(const Vec3& a, const Vec3& b, int joint) {
    const double len = norm(sub(b, a));
    if (!(len >= kMinBoneMetres)) return 0;
    const Vec3 e0 = scale(sub(b, a), 1 / len);
    const Vec3 helper = std::abs(e0[1]) < 0.9 ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
    const Vec3 e1 = normalized(cross(e0, helper));
    const double w = std::clamp(0.1 * len, 0.002, 0.04);
    box(scale(add(a, b), 0.5), {e0, e1, cross(e0, e1)}, {len / 2, w, w}, joint);
    return w;
  }
  void cube(const Vec3& c, double half, int joint) {
    box(c, {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}, {half, half, half}, joint);
  }
};

void check_writable(const Skeleton& skeleton, const Motion& motion) {
  const std::string w = "glTF writer";
  skeleton.validate(w);
  const int J = skeleton.n_joints();
  check_input(J <= kMaxJoints, w, "more than 65535 joints");
  check_input(skeleton.up_axis == 1, w, "the skeleton must be Y up (convert the motion first)");
  check_input(motion.n_joints == J, w,
              "motion has " + std::to_string(motion.n_joints) + " joints, skeleton " + std::to_string(J));
  check_input(motion.n_frames >= 1, w, "motion has no frames");
  check_input(
      motion.rotations.size() == size_t(motion.n_frames) * J && motion.root_positions.size() == size_t(motion.n_frames),
      w, "motion arrays do not match its frame and joint counts");
  check_input(std::isfinite(motion.fps) && motion.fps > 0, w, "fps must be positive");
  auto finite = [](const auto& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
  };
  for (const Vec3& v : skeleton.offsets) check_input(finite(v), w, "skeleton offsets must be finite");
  for (const Vec3& v : skeleton.end_sites) check_input(finite(v), w, "skeleton end sites must be finite");
  for (const Vec3& v : motion.root_positions) check_input(finite(v), w, "root positions must be finite");
  for (const Mat3& m : motion.rotations) check_input(finite(m), w, "rotations must be finite");
}

}  // namespace

std::string format_glb(const Skeleton& skeleton, const Motion& motion) {
  check_writable(skeleton, motion);
  const int J = skeleton.n_joints(), F = motion.n_frames;
  const double metres = skeleton.metres_per_unit;
  std::vector<std::vector<int>> children(J);
  for (int j = 1; j < J; ++j) children[skeleton.parents[j]].push_back(j);

  // Rest pose: identity rotations, the root at its first-frame position.
  std::vector<Vec3> rest(J), global(J);
  for (int j = 0; j < J; ++j) {
    rest[j] = j == 0 ? scale(motion.root_positions[0], metres) : scale(skeleton.offsets[j], metres);
    global[j] = j == 0 ? rest[j] : add(global[skeleton.parents[j]], rest[j]);
    for (double c : global[j])
      check_input(std::abs(c) < 1e30, "glTF writer", "joint positions exceed single precision");
  }

  BinBuilder bin;
  // Nodes: 0 = "Armature", 1 + j = joint j, J + 1 = the skinned mesh (a scene root, as the spec asks).
  ojson nodes = ojson::array();
  nodes.push_back({{"name", "Armature"}, {"children", ojson::array({1})}});
  for (int j = 0; j < J; ++j) {
    ojson node = {{"name", skeleton.names[j]}, {"translation", {rest[j][0], rest[j][1], rest[j][2]}}};
    if (!children[j].empty()) {
      node["children"] = ojson::array();
      for (int c : children[j]) node["children"].push_back(1 + c);
    }
    nodes.push_back(node);
  }
  nodes.push_back({{"name", "Body"}, {"mesh", 0}, {"skin", 0}});

  // Skin: the inverse of each joint's global rest transform, a translation (column-major MAT4).
  std::vector<float> ibm;
  for (int j = 0; j < J; ++j)
    ibm.insert(ibm.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, float(-global[j][0]), float(-global[j][1]),
                           float(-global[j][2]), 1});
  ojson skin = {
      {"name", "Skeleton"}, {"inverseBindMatrices", bin.accessor(ibm, kFloat, "MAT4", 16)}, {"joints", ojson::array()}};
  for (int j = 0; j < J; ++j) skin["joints"].push_back(1 + j);

  // Animation: frame i at i / fps; per joint its local rotation (xyzw), the root's translation.
  std::vector<float> times(F);
  for (int i = 0; i < F; ++i) {
    times[i] = float(i / motion.fps);
    check_input(i == 0 || times[i] > times[i - 1], "glTF writer", "fps too high for single-precision times");
  }
  const int input = bin.accessor(times, kFloat, "SCALAR", 1, 0, true);
  ojson samplers = ojson::array(), channels = ojson::array();
  auto channel = [&](int output, int joint, const char* path) {
    samplers.push_back({{"input", input}, {"interpolation", "LINEAR"}, {"output", output}});
    channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", 1 + joint}, {"path", path}}}});
  };
  for (int j = 0; j < J; ++j) {
    std::vector<float> xyzw;
    Quat prev{1, 0, 0, 0};
    for (int i = 0; i < F; ++i) {
      Quat q = rotation_quaternion(motion.rotation(i, j));
      if (q[0] * prev[0] + q[1] * prev[1] + q[2] * prev[2] + q[3] * prev[3] < 0)
        for (double& c : q) c = -c;  // the same rotation, no flip for LINEAR to interpolate across
      xyzw.insert(xyzw.end(), {float(q[1]), float(q[2]), float(q[3]), float(q[0])});
      prev = q;
    }
    channel(bin.accessor(xyzw, kFloat, "VEC4", 4), j, "rotation");
  }
  std::vector<float> root;
  for (const Vec3& p : motion.root_positions)
    for (int k = 0; k < 3; ++k) root.push_back(float(p[k] * metres));
  channel(bin.accessor(root, kFloat, "VEC3", 3), 0, "translation");

  // Body: a box from each joint to each child (or its End Site), a cube on the other leaves.
  Body body;
  std::vector<double> width(J, 0);  // half-width of the bone into each joint
  for (int j = 0; j < J; ++j) {
    for (int c : children[j]) width[c] = body.bone(global[j], global[c], j);
    if (children[j].empty()) {
      const bool site = j < int(skeleton.has_end_site.size()) && skeleton.has_end_site[j];
      const double w = site ? body.bone(global[j], add(global[j], scale(skeleton.end_sites[j], metres)), j) : 0;
      if (w == 0) body.cube(global[j], width[j] > 0 ? std::max(width[j], 0.002) : 0.02, j);
    }
  }
  ojson attributes = {{"POSITION", bin.accessor(body.positions, kFloat, "VEC3", 3, kArrayBuffer, true)},
                      {"NORMAL", bin.accessor(body.normals, kFloat, "VEC3", 3, kArrayBuffer)},
                      {"JOINTS_0", bin.accessor(body.joints, kUnsignedShort, "VEC4", 4, kArrayBuffer)},
                      {"WEIGHTS_0", bin.accessor(body.weights, kFloat, "VEC4", 4, kArrayBuffer)}};
  int indices;
  if (body.positions.size() / 3 <= 65535) {
    std::vector<uint16_t> short_indices(body.indices.begin(), body.indices.end());
    indices = bin.accessor(short_indices, kUnsignedShort, "SCALAR", 1, kElementArrayBuffer);
  } else {
    indices = bin.accessor(body.indices, kUnsignedInt, "SCALAR", 1, kElementArrayBuffer);
  }

  ojson doc = {
      {"asset", {{"version", "2.0"}, {"generator", "pcmdm"}}},
      {"scene", 0},
      {"scenes", ojson::array({{{"name", "Scene"}, {"nodes", ojson::array({0, J + 1})}}})},
      {"nodes", nodes},
      {"skins", ojson::array({skin})},
      {"animations", ojson::array({{{"name", "motion"}, {"samplers", samplers}, {"channels", channels}}})},
      {"meshes",
       ojson::array(
           {{{"name", "Body"},
             {"primitives", ojson::array({{{"attributes", attributes}, {"indices", indices}, {"material", 0}}})}}})},
      {"materials",
       ojson::array(
           {{{"name", "Bone"},
             {"pbrMetallicRoughness",
              {{"baseColorFactor", {0.8, 0.8, 0.8, 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.7}}}}})},
      {"buffers", ojson::array({{{"byteLength", bin.bin().size()}}})},
      {"bufferViews", bin.views()},
      {"accessors", bin.accessors()},
  };
  std::string text = doc.dump(-1, ' ', false, ojson::error_handler_t::replace);  // names need not be UTF-8
  pad(text, ' ');

  std::string out;
  put_u32(out, kMagic);
  put_u32(out, 2);
  put_u32(out, uint32_t(12 + 8 + text.size() + 8 + bin.bin().size()));
  put_u32(out, uint32_t(text.size()));
  put_u32(out, kJsonChunk);
  out += text;
  put_u32(out, uint32_t(bin.bin().size()));
  put_u32(out, kBinChunk);
  out += bin.bin();
  check_input(out.size() <= std::numeric_limits<uint32_t>::max(), "glTF writer", "file larger than 4 GiB");
  return out;
}

void write_glb(const std::string& path, const Skeleton& skeleton, const Motion& motion) {
  write_file_atomic(path, format_glb(skeleton, motion));
}

// ---------------------------------------------------------------------------------------------
// Reader

namespace {

using json = nlohmann::json;

class GlbReader {
 public:
  GlbReader(const std::string& bytes, const std::string& where) : bytes_(bytes), where_(where) {}

  GlbContents read() {
    read_container();
    read_buffer();
    GlbContents out;
    read_joints(out);
    read_animation(out);
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { fail_input(where_, what); }
  void check(bool cond, const std::string& what) const {
    if (!cond) fail(what);
  }

  // --- JSON access: every member is checked for presence, type and range.
  const json& member(const json& obj, const char* key, const std::string& what) const {
    auto it = obj.find(key);
    check(it != obj.end(), what + " has no \"" + key + "\"");
    return *it;
  }
  const json& list(const json& v, const std::string& what) const {
    check(v.is_array(), what + " must be an array");
    return v;
  }
  const json& element(const json& top, const char* key, int64_t index, const std::string& what) const {
    const json& arr = list(member(top, key, "the file"), std::string("\"") + key + "\"");
    check(index >= 0 && uint64_t(index) < arr.size(), what + " index " + std::to_string(index) + " is not in \"" + key +
                                                          "\" (" + std::to_string(arr.size()) + " entries)");
    const json& e = arr[size_t(index)];
    check(e.is_object(), std::string(key) + "[" + std::to_string(index) + "] must be an object");
    return e;
  }
  int64_t integer(const json& v, const std::string& what, int64_t lo, int64_t hi) const {
    check(v.is_number_integer(), what + " must be an integer");
    bool fits;
    if (v.is_number_unsigned()) {  // json keeps non-negative integers unsigned
      const uint64_t u = v.get<uint64_t>();
      fits = hi >= 0 && u <= uint64_t(hi) && (lo <= 0 || u >= uint64_t(lo));
    } else {
      fits = v.get<int64_t>() >= lo && v.get<int64_t>() <= hi;
    }
    check(fits, what + " must be in " + std::to_string(lo) + ".." + std::to_string(hi));
    return v.is_number_unsigned() ? int64_t(v.get<uint64_t>()) : v.get<int64_t>();
  }
  int64_t integer_or(const json& obj, const char* key, int64_t fallback, const std::string& what, int64_t lo,
                     int64_t hi) const {
    auto it = obj.find(key);
    return it == obj.end() ? fallback : integer(*it, what + " \"" + key + "\"", lo, hi);
  }
  std::string string_or(const json& obj, const char* key, const std::string& fallback, const std::string& what) const {
    auto it = obj.find(key);
    if (it == obj.end()) return fallback;
    check(it->is_string(), what + " \"" + key + "\" must be a string");
    return it->get<std::string>();
  }

  // --- The container: header, JSON chunk, optional BIN chunk, further chunks skipped.
  void read_container() {
    check(bytes_.size() >= 12, "not a GLB file: " + std::to_string(bytes_.size()) + " bytes, shorter than the header");
    check(get_u32(bytes_, 0) == kMagic, "not a GLB file (no \"glTF\" magic)");
    check(get_u32(bytes_, 4) == 2, "GLB version " + std::to_string(get_u32(bytes_, 4)) + ", expected 2");
    check(get_u32(bytes_, 8) == bytes_.size(), "header says " + std::to_string(get_u32(bytes_, 8)) +
                                                   " bytes, the file has " + std::to_string(bytes_.size()));
    size_t at = 12;
    for (int chunk = 0; at < bytes_.size(); ++chunk) {
      check(bytes_.size() - at >= 8, "chunk " + std::to_string(chunk) + " header is truncated");
      const uint64_t length = get_u32(bytes_, at), type = get_u32(bytes_, at + 4);
      check(length <= bytes_.size() - at - 8, "chunk " + std::to_string(chunk) + " of " + std::to_string(length) +
                                                  " bytes runs past the end of the file");
      check(length % 4 == 0,
            "chunk " + std::to_string(chunk) + " length " + std::to_string(length) + " is not a multiple of 4");
      if (chunk == 0) {
        check(type == kJsonChunk, "the first chunk is not JSON");
        json_ = std::string_view(bytes_).substr(at + 8, length);
      } else if (chunk == 1 && type == kBinChunk) {
        bin_offset_ = at + 8;
        bin_size_ = length;
      } else {
        check(type != kJsonChunk && type != kBinChunk, "chunk " + std::to_string(chunk) + " repeats JSON or BIN");
      }
      at += 8 + length;
    }
    check(at > 12, "no JSON chunk");
    try {
      doc_ = json::parse(json_.begin(), json_.end());
    } catch (const json::exception& e) {
      fail(std::string("JSON chunk is not valid JSON: ") + e.what());
    }
    check(doc_.is_object(), "JSON chunk must be an object");
    const json& asset = member(doc_, "asset", "the file");
    check(asset.is_object(), "\"asset\" must be an object");
    check(string_or(asset, "version", "", "asset") == "2.0", "asset version must be \"2.0\"");
  }

  // The one buffer: the BIN chunk (at least byteLength, at most 3 bytes of padding more).
  void read_buffer() {
    auto it = doc_.find("buffers");
    if (it == doc_.end()) return;  // then no accessor can be read
    check(it->is_array() && it->size() <= 1, "\"buffers\" must be an array of at most one buffer (the BIN chunk)");
    if (it->empty()) return;
    const json& b = (*it)[0];
    check(b.is_object(), "buffers[0] must be an object");
    check(b.find("uri") == b.end(), "buffers[0] has a uri: external buffers are not supported");
    buffer_length_ = uint64_t(integer(member(b, "byteLength", "buffers[0]"), "buffers[0] byteLength", 1,
                                      std::numeric_limits<uint32_t>::max()));
    check(bin_size_ >= buffer_length_ && bin_size_ - buffer_length_ <= 3,
          "buffers[0] byteLength " + std::to_string(buffer_length_) + " does not match the BIN chunk of " +
              std::to_string(bin_size_) + " bytes");
  }

  // FLOAT data of an accessor with `components` per element; every byte range checked.
  std::vector<float> floats(int64_t index, const char* type, int components, const std::string& what) {
    const std::string w = what + " (accessor " + std::to_string(index) + ")";
    const json& a = element(doc_, "accessors", index, what + " accessor");
    check(a.find("sparse") == a.end(), w + " is sparse (not supported)");
    check(integer(member(a, "componentType", w), w + " componentType", 0, 1 << 30) == kFloat,
          w + " componentType must be FLOAT (5126)");
    check(string_or(a, "type", "", w) == type, w + " type must be " + type);
    auto norm = a.find("normalized");
    check(norm == a.end() || (norm->is_boolean() && !norm->get<bool>()), w + " must not be normalized");
    const uint64_t count =
        uint64_t(integer(member(a, "count", w), w + " count", 1, std::numeric_limits<uint32_t>::max()));
    const uint64_t offset = uint64_t(integer_or(a, "byteOffset", 0, w, 0, std::numeric_limits<uint32_t>::max()));
    const int64_t view_index =
        integer(member(a, "bufferView", w), w + " bufferView", 0, std::numeric_limits<int32_t>::max());
    const std::string vw = "bufferView " + std::to_string(view_index);
    const json& v = element(doc_, "bufferViews", view_index, w + " bufferView");
    check(integer(member(v, "buffer", vw), vw + " buffer", 0, 0) == 0, vw + " buffer must be 0");
    const uint64_t view_offset = uint64_t(integer_or(v, "byteOffset", 0, vw, 0, std::numeric_limits<uint32_t>::max()));
    const uint64_t view_length =
        uint64_t(integer(member(v, "byteLength", vw), vw + " byteLength", 1, std::numeric_limits<uint32_t>::max()));
    check(view_offset + view_length <= buffer_length_,
          vw + " (bytes " + std::to_string(view_offset) + ".." + std::to_string(view_offset + view_length) +
              ") runs past the buffer of " + std::to_string(buffer_length_));
    const uint64_t element_size = 4u * components;
    const uint64_t stride = uint64_t(integer_or(v, "byteStride", int64_t(element_size), vw, 4, 252));
    check(stride % 4 == 0 && stride >= element_size, vw + " byteStride " + std::to_string(stride) +
                                                         " does not fit elements of " + std::to_string(element_size) +
                                                         " bytes");
    check((view_offset + offset) % 4 == 0, w + " is not aligned to 4 bytes");
    // count <= 2^32 and stride <= 252, so this cannot overflow.
    check(offset + (count - 1) * stride + element_size <= view_length, w + ": " + std::to_string(count) +
                                                                           " elements run past " + vw + " of " +
                                                                           std::to_string(view_length) + " bytes");
    // Accessors may alias the same bytes; reading more in all than the BIN chunk holds would let a
    // small file ask for a large result.
    read_bytes_ += count * element_size;
    check(read_bytes_ <= bin_size_, "accessors read more data than the BIN chunk holds (aliased accessors)");
    std::vector<float> out(count * components);
    const size_t base = bin_offset_ + view_offset + offset;
    for (uint64_t i = 0; i < count; ++i)
      for (int c = 0; c < components; ++c) {
        const float f = get_f32(bytes_, base + i * stride + 4 * c);
        check(std::isfinite(f), w + " holds a value that is not finite");
        out[i * components + c] = f;
      }
    return out;
  }

  // Joints: the first skin's, in order; parents from the nodes' children.
  void read_joints(GlbContents& out) {
    const json& nodes = list(member(doc_, "nodes", "the file"), "\"nodes\"");
    const int64_t N = int64_t(nodes.size());
    std::vector<int64_t> parent(N, -1);
    for (int64_t n = 0; n < N; ++n) {
      const json& node = element(doc_, "nodes", n, "node");
      auto kids = node.find("children");
      if (kids == node.end()) continue;
      for (const json& k : list(*kids, "node " + std::to_string(n) + " children")) {
        const int64_t c = integer(k, "node " + std::to_string(n) + " child", 0, N - 1);
        check(c != n, "node " + std::to_string(n) + " is its own child");
        check(parent[c] < 0, "node " + std::to_string(c) + " has more than one parent");
        parent[c] = n;
      }
    }
    // Every node reachable from a root: no cycles.
    std::vector<int64_t> order;
    for (int64_t n = 0; n < N; ++n)
      if (parent[n] < 0) order.push_back(n);
    for (size_t i = 0; i < order.size(); ++i) {
      const json& node = nodes[size_t(order[i])];
      auto kids = node.find("children");
      if (kids != node.end())
        for (const json& k : *kids) order.push_back(k.get<int64_t>());
    }
    check(int64_t(order.size()) == N, "the node hierarchy has a cycle");

    const json& skin = element(doc_, "skins", 0, "skin");
    const json& joints = list(member(skin, "joints", "skins[0]"), "skins[0] joints");
    check(!joints.empty() && joints.size() <= size_t(kMaxJoints), "skins[0] must have 1..65535 joints");
    const int J = int(joints.size());
    joint_of_.assign(N, -1);
    node_of_.resize(J);
    for (int j = 0; j < J; ++j) {
      const int64_t n = integer(joints[j], "skins[0] joint", 0, N - 1);
      check(joint_of_[n] < 0, "node " + std::to_string(n) + " is a joint twice");
      joint_of_[n] = j;
      node_of_[j] = n;
    }
    std::set<std::string> seen;
    for (int j = 0; j < J; ++j) {
      const json& node = nodes[size_t(node_of_[j])];
      const std::string w = "joint node " + std::to_string(node_of_[j]);
      const std::string name = string_or(node, "name", "", w);
      check(seen.insert(name).second, w + ": joint name '" + name.substr(0, 40) + "' appears twice");
      for (const char* key : {"matrix", "rotation", "scale"})
        check(node.find(key) == node.end(), w + " has a rest " + key + " (not supported)");
      Vec3 t{0, 0, 0};
      auto tr = node.find("translation");
      if (tr != node.end()) {
        check(tr->is_array() && tr->size() == 3, w + " translation must be 3 numbers");
        for (int k = 0; k < 3; ++k) {
          check((*tr)[k].is_number(), w + " translation must be 3 numbers");
          t[k] = (*tr)[k].get<double>();
          check(std::abs(t[k]) <= kMaxMetres, w + " translation is not finite or beyond 1000 km");
        }
      }
      const int64_t p = parent[node_of_[j]];
      const int pj = p < 0 ? -1 : joint_of_[p];
      check((j == 0) == (pj < 0), w + (j == 0 ? " (the first joint) must not have a joint as parent"
                                              : " has no joint as parent, but only the first joint may be the root"));
      check(pj < j, w + ": its parent joint comes after it");
      out.names.push_back(name);
      out.parents.push_back(pj);
      out.rest_translations.push_back(t);
    }
  }

  // The first animation: one time input, one rotation channel per joint, the root's translation.
  void read_animation(GlbContents& out) {
    const json& anim = element(doc_, "animations", 0, "animation");
    const json& samplers = list(member(anim, "samplers", "animations[0]"), "animations[0] samplers");
    const json& channels = list(member(anim, "channels", "animations[0]"), "animations[0] channels");
    const int J = out.n_joints();
    std::vector<int64_t> rotation_sampler(J, -1);
    int64_t translation_sampler = -1;
    for (size_t c = 0; c < channels.size(); ++c) {
      const std::string w = "animation channel " + std::to_string(c);
      const json& ch = channels[c];
      check(ch.is_object(), w + " must be an object");
      const int64_t s = integer(member(ch, "sampler", w), w + " sampler", 0, int64_t(samplers.size()) - 1);
      const json& target = member(ch, "target", w);
      check(target.is_object(), w + " target must be an object");
      const int64_t node =
          integer(member(target, "node", w + " target"), w + " target node", 0, int64_t(joint_of_.size()) - 1);
      const int j = joint_of_[node];
      check(j >= 0, w + " animates node " + std::to_string(node) + ", which is not a joint");
      const std::string path = string_or(target, "path", "", w + " target");
      if (path == "rotation") {
        check(rotation_sampler[j] < 0,
              w + ": a second rotation channel for joint '" + out.names[j].substr(0, 40) + "'");
        rotation_sampler[j] = s;
      } else if (path == "translation") {
        check(j == 0, w + ": a translation channel on a joint other than the root");
        check(translation_sampler < 0, w + ": a second translation channel for the root");
        translation_sampler = s;
      } else {
        fail(w + " path '" + path.substr(0, 40) + "' is not supported (rotation or translation only)");
      }
    }
    int64_t input = -1;
    auto sampler = [&](int64_t s) -> int64_t {  // checks the sampler, returns its output accessor
      const std::string w = "animation sampler " + std::to_string(s);
      const json& sm = samplers[size_t(s)];
      check(sm.is_object(), w + " must be an object");
      check(string_or(sm, "interpolation", "LINEAR", w) == "LINEAR", w + " interpolation must be LINEAR");
      const int64_t in = integer(member(sm, "input", w), w + " input", 0, std::numeric_limits<int32_t>::max());
      check(input < 0 || in == input, w + " has its own time input (one shared input is supported)");
      input = in;
      return integer(member(sm, "output", w), w + " output", 0, std::numeric_limits<int32_t>::max());
    };
    for (int j = 0; j < J; ++j)
      check(rotation_sampler[j] >= 0, "joint '" + out.names[j].substr(0, 40) + "' has no rotation channel");
    std::vector<int64_t> outputs(J);
    for (int j = 0; j < J; ++j) outputs[j] = sampler(rotation_sampler[j]);
    const int64_t translation_output = translation_sampler >= 0 ? sampler(translation_sampler) : -1;

    const std::vector<float> times = floats(input, "SCALAR", 1, "animation input");
    for (size_t i = 0; i < times.size(); ++i)
      check(times[i] >= 0 && (i == 0 || times[i] > times[i - 1]),
            "animation times must be >= 0 and strictly increasing");
    const size_t F = times.size();
    out.times.assign(times.begin(), times.end());
    out.rotations.resize(F * J);
    for (int j = 0; j < J; ++j) {
      const std::string w = "rotation of joint '" + out.names[j].substr(0, 40) + "'";
      const std::vector<float> xyzw = floats(outputs[j], "VEC4", 4, w);
      check(xyzw.size() == 4 * F,
            w + " has " + std::to_string(xyzw.size() / 4) + " keys for " + std::to_string(F) + " times");
      for (size_t i = 0; i < F; ++i) {
        Quat q{xyzw[4 * i + 3], xyzw[4 * i], xyzw[4 * i + 1], xyzw[4 * i + 2]};
        const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        check(std::abs(n - 1) < 1e-3, w + " frame " + std::to_string(i) + " is not a unit quaternion");
        for (double& c : q) c /= n;
        out.rotations[i * J + j] = q;
      }
    }
    if (translation_output < 0) {
      out.root_translations.assign(F, out.rest_translations[0]);
      return;
    }
    const std::vector<float> p = floats(translation_output, "VEC3", 3, "root translation");
    check(p.size() == 3 * F,
          "root translation has " + std::to_string(p.size() / 3) + " keys for " + std::to_string(F) + " times");
    for (size_t i = 0; i < F; ++i) {
      const Vec3 t{p[3 * i], p[3 * i + 1], p[3 * i + 2]};
      for (double c : t) check(std::abs(c) <= kMaxMetres, "root translation beyond 1000 km");
      out.root_translations.push_back(t);
    }
  }

  const std::string& bytes_;
  const std::string& where_;
  std::string_view json_;
  json doc_;
  size_t bin_offset_ = 0;
  uint64_t bin_size_ = 0, buffer_length_ = 0, read_bytes_ = 0;
  std::vector<int> joint_of_;     // per node: its joint index, or -1
  std::vector<int64_t> node_of_;  // per joint: its node
};

}  // namespace

GlbContents parse_glb(const std::string& bytes, const std::string& where) {
  try {
    return GlbReader(bytes, where).read();
  } catch (const nlohmann::json::exception& e) {  // a safety net: every access above is checked first
    fail_input(where, std::string("malformed glTF JSON: ") + e.what());
  }
}

}  // namespace pcmdm
