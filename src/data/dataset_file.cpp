// The .pcd dataset cache: header, JSON metadata, raw float32 arrays (see dataset_file.h).
#include "data/dataset_file.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "motion/heading_names.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {

namespace {

using nlohmann::json;

constexpr char kMagic[8] = {'P', 'C', 'M', 'D', 'M', 'D', 'S', '1'};
constexpr size_t kHeaderBytes = 8 + 4 + 4 + 8;
constexpr int64_t kMaxFramesPerSample = 10'000'000;
constexpr int kMaxJoints = 1024;

bool little_endian() {
  const uint16_t one = 1;
  uint8_t b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

template <typename T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

json vec3(const Vec3& v) { return json::array({v[0], v[1], v[2]}); }

json skeleton_json(const Skeleton& sk) {
  json offsets = json::array(), ends = json::array(), has_end = json::array();
  for (int j = 0; j < sk.n_joints(); ++j) {
    offsets.push_back(vec3(sk.offsets[j]));
    ends.push_back(vec3(sk.end_sites[j]));
    has_end.push_back(bool(sk.has_end_site[j]));
  }
  return {{"names", sk.names},
          {"parents", sk.parents},
          {"offsets", offsets},
          {"end_sites", ends},
          {"has_end_site", has_end},
          {"up_axis", sk.up_axis},
          {"metres_per_unit", sk.metres_per_unit}};
}

json sample_json(const Sample& s) {
  json segs = json::array();
  for (const Segment& g : s.segments) segs.push_back({{"n_frames", g.n_frames}, {"texts", g.texts}});
  return {{"source", s.source}, {"split", split_name(s.split)}, {"first_frame", s.first_frame}, {"segments", segs}};
}

// Typed access to the metadata, every failure a BadInput naming the file and the field.
class Reader {
 public:
  explicit Reader(std::string where) : where_(std::move(where)) {}
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    fail_input(where_, "metadata field '" + field + "': " + what);
  }
  const json& at(const json& obj, const std::string& key, const std::string& path) const {
    if (!obj.is_object()) fail(path, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(path + "." + key, "missing");
    return *it;
  }
  double number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, "not finite");
    return d;
  }
  int64_t integer(const json& v, const std::string& path, int64_t lo, int64_t hi) const {
    if (!v.is_number_integer()) fail(path, "expected an integer");
    const int64_t i = v.get<int64_t>();
    if (i < lo || i > hi)
      fail(path, std::to_string(i) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
    return i;
  }
  std::string string(const json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, "expected a string");
    return v.get<std::string>();
  }
  bool boolean(const json& v, const std::string& path) const {
    if (!v.is_boolean()) fail(path, "expected true or false");
    return v.get<bool>();
  }
  const json& array(const json& v, const std::string& path, size_t expected_size = size_t(-1)) const {
    if (!v.is_array()) fail(path, "expected an array");
    if (expected_size != size_t(-1) && v.size() != expected_size)
      fail(path, "expected " + std::to_string(expected_size) + " entries, found " + std::to_string(v.size()));
    return v;
  }
  Vec3 vec3(const json& v, const std::string& path) const {
    array(v, path, 3);
    return {number(v[0], path), number(v[1], path), number(v[2], path)};
  }
  std::vector<std::string> strings(const json& v, const std::string& path) const {
    std::vector<std::string> r;
    for (size_t i = 0; i < array(v, path).size(); ++i) r.push_back(string(v[i], path + "[" + std::to_string(i) + "]"));
    return r;
  }
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

Skeleton read_skeleton(const Reader& r, const json& j) {
  Skeleton sk;
  sk.names = r.strings(r.at(j, "names", "skeleton"), "skeleton.names");
  const size_t J = sk.names.size();
  if (J < 1 || J > size_t(kMaxJoints)) r.fail("skeleton.names", "expected 1..1024 joints");
  const json& parents = r.array(r.at(j, "parents", "skeleton"), "skeleton.parents", J);
  const json& offsets = r.array(r.at(j, "offsets", "skeleton"), "skeleton.offsets", J);
  const json& ends = r.array(r.at(j, "end_sites", "skeleton"), "skeleton.end_sites", J);
  const json& has_end = r.array(r.at(j, "has_end_site", "skeleton"), "skeleton.has_end_site", J);
  for (size_t i = 0; i < J; ++i) {
    sk.parents.push_back(static_cast<int>(r.integer(parents[i], "skeleton.parents", -1, kMaxJoints)));
    sk.offsets.push_back(r.vec3(offsets[i], "skeleton.offsets"));
    sk.end_sites.push_back(r.vec3(ends[i], "skeleton.end_sites"));
    sk.has_end_site.push_back(r.boolean(has_end[i], "skeleton.has_end_site"));
  }
  sk.up_axis = static_cast<int>(r.integer(r.at(j, "up_axis", "skeleton"), "skeleton.up_axis", 0, 2));
  sk.metres_per_unit = r.number(r.at(j, "metres_per_unit", "skeleton"), "skeleton.metres_per_unit");
  if (sk.metres_per_unit <= 0) r.fail("skeleton.metres_per_unit", "must be positive");
  sk.validate(r.where());
  return sk;
}

FeatureOptions read_feature_options(const Reader& r, const json& j) {
  FeatureOptions o;
  const std::string h = r.string(r.at(j, "heading", "feature_options"), "feature_options.heading");
  if (h == "reference")
    o.heading = HeadingMode::Reference;
  else if (h == "robust")
    o.heading = HeadingMode::Robust;
  else if (h == "none")
    o.heading = HeadingMode::None;
  else
    r.fail("feature_options.heading", "unknown heading '" + h + "'");
  o.add_quarter_turn = r.boolean(r.at(j, "add_quarter_turn", "feature_options"), "feature_options.add_quarter_turn");
  return o;
}

std::vector<Sample> read_samples(const Reader& r, const json& list, const std::string& name, size_t n_segments) {
  std::vector<Sample> out;
  r.array(list, name);
  out.reserve(list.size());
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = name + "[" + std::to_string(i) + "]";
    const json& j = list[i];
    Sample s;
    s.source = r.string(r.at(j, "source", path), path + ".source");
    s.split = parse_split(r.string(r.at(j, "split", path), path + ".split"), r.where() + ": " + path);
    s.first_frame =
        static_cast<int>(r.integer(r.at(j, "first_frame", path), path + ".first_frame", 0, kMaxFramesPerSample * 100));
    const json& segs = r.array(r.at(j, "segments", path), path + ".segments", n_segments);
    int64_t total = 0;
    for (size_t k = 0; k < segs.size(); ++k) {
      const std::string sp = path + ".segments[" + std::to_string(k) + "]";
      Segment g;
      g.n_frames = static_cast<int>(r.integer(r.at(segs[k], "n_frames", sp), sp + ".n_frames", 1, kMaxFramesPerSample));
      g.texts = r.strings(r.at(segs[k], "texts", sp), sp + ".texts");
      if (g.texts.empty()) r.fail(sp + ".texts", "no text");
      total += g.n_frames;
      s.segments.push_back(std::move(g));
    }
    if (total > kMaxFramesPerSample) r.fail(path, "more than 10000000 frames");
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

std::string serialize_dataset(const Dataset& ds) {
  if (!little_endian()) fail_internal("the .pcd format is little-endian; big-endian hosts are not supported");
  const size_t dim = size_t(ds.dim);
  if (ds.mean.size() != dim || ds.std.size() != dim) fail_internal("dataset normalisation not computed");
  json clips = json::array(), pairs = json::array(), sources = json::array();
  size_t n_floats = 2 * dim;
  for (const auto* list : {&ds.clips, &ds.pairs})
    for (const Sample& s : *list) {
      if (s.features.size() != size_t(s.n_frames()) * dim) fail_internal("sample features do not match its frames");
      (list == &ds.clips ? clips : pairs).push_back(sample_json(s));
      n_floats += s.features.size();
    }
  for (const Source& s : ds.sources)
    sources.push_back({{"name", s.name}, {"split", split_name(s.split)}, {"n_frames", s.n_frames}});
  const json meta = {
      {"format", "pcmdm-dataset"},
      {"name", ds.name},
      {"fps", ds.fps},
      {"dim", ds.dim},
      {"min_len", ds.min_len},
      {"max_len", ds.max_len},
      {"eval_split", split_name(ds.eval_split)},
      {"feature_options",
       {{"heading", heading_name(ds.feature_options.heading)},
        {"add_quarter_turn", ds.feature_options.add_quarter_turn}}},
      {"skeleton", skeleton_json(ds.skeleton)},
      {"clips", clips},
      {"pairs", pairs},
      {"sources", sources},
      {"warnings", ds.warnings},
  };
  const std::string text = meta.dump(-1, ' ', false, json::error_handler_t::replace);

  std::string out;
  out.reserve(kHeaderBytes + text.size() + 8 + n_floats * 4);
  out.append(kMagic, 8);
  put<uint32_t>(out, kDatasetFormatVersion);
  put<uint32_t>(out, 0);
  put<uint64_t>(out, text.size());
  out += text;
  put<uint64_t>(out, n_floats);
  auto floats = [&](const std::vector<float>& v) {
    out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
  };
  floats(ds.mean);
  floats(ds.std);
  for (const Sample& s : ds.clips) floats(s.features);
  for (const Sample& s : ds.pairs) floats(s.features);
  return out;
}

namespace {

// Sequential reads from memory or a file, with the total size known up front.
class ByteReader {
 public:
  virtual ~ByteReader() = default;
  virtual uint64_t size() const = 0;
  virtual void read(char* dst, size_t n) = 0;  // the caller has checked that n bytes remain
};

class MemoryReader : public ByteReader {
 public:
  explicit MemoryReader(const std::string& bytes) : bytes_(bytes) {}
  uint64_t size() const override { return bytes_.size(); }
  void read(char* dst, size_t n) override {
    std::memcpy(dst, bytes_.data() + pos_, n);
    pos_ += n;
  }

 private:
  const std::string& bytes_;
  size_t pos_ = 0;
};

class FileReader : public ByteReader {
 public:
  FileReader(std::ifstream& in, uint64_t size, std::string where) : in_(in), size_(size), where_(std::move(where)) {}
  uint64_t size() const override { return size_; }
  void read(char* dst, size_t n) override {
    if (!in_.read(dst, std::streamsize(n))) fail_input(where_, "read failed");
  }

 private:
  std::ifstream& in_;
  uint64_t size_;
  std::string where_;
};

template <typename T>
T read_value(ByteReader& in) {
  T v;
  in.read(reinterpret_cast<char*>(&v), sizeof v);
  return v;
}

Dataset dataset_from_metadata(const json& meta, const std::string& where) {
  const Reader r(where);
  Dataset ds;
  ds.name = r.string(r.at(meta, "name", "meta"), "name");
  ds.fps = r.number(r.at(meta, "fps", "meta"), "fps");
  if (ds.fps <= 0) r.fail("fps", "must be positive");
  ds.skeleton = read_skeleton(r, r.at(meta, "skeleton", "meta"));
  ds.feature_options = read_feature_options(r, r.at(meta, "feature_options", "meta"));
  ds.dim = static_cast<int>(r.integer(r.at(meta, "dim", "meta"), "dim", 1, 3 + 6 * kMaxJoints));
  if (ds.dim != feature_dim(ds.skeleton.n_joints()))
    r.fail("dim",
           std::to_string(ds.dim) + " does not match 3 + 6 x " + std::to_string(ds.skeleton.n_joints()) + " joints");
  ds.min_len = static_cast<int>(r.integer(r.at(meta, "min_len", "meta"), "min_len", 1, kMaxFramesPerSample));
  ds.max_len = static_cast<int>(r.integer(r.at(meta, "max_len", "meta"), "max_len", ds.min_len, kMaxFramesPerSample));
  ds.eval_split = parse_split(r.string(r.at(meta, "eval_split", "meta"), "eval_split"), where);
  ds.clips = read_samples(r, r.at(meta, "clips", "meta"), "clips", 1);
  ds.pairs = read_samples(r, r.at(meta, "pairs", "meta"), "pairs", 2);
  const json& sources = r.array(r.at(meta, "sources", "meta"), "sources");
  for (size_t i = 0; i < sources.size(); ++i) {
    const std::string p = "sources[" + std::to_string(i) + "]";
    ds.sources.push_back(
        {r.string(r.at(sources[i], "name", p), p + ".name"),
         parse_split(r.string(r.at(sources[i], "split", p), p + ".split"), where),
         static_cast<int>(r.integer(r.at(sources[i], "n_frames", p), p + ".n_frames", 0, kMaxFramesPerSample * 100))});
  }
  ds.warnings = r.strings(r.at(meta, "warnings", "meta"), "warnings");
  return ds;
}

Dataset read_dataset(ByteReader& in, const std::string& where) {
  if (!little_endian()) fail_internal("the .pcd format is little-endian; big-endian hosts are not supported");
  const uint64_t size = in.size();
  char magic[8] = {};
  if (size >= kHeaderBytes) in.read(magic, 8);
  check_input(size >= kHeaderBytes && std::memcmp(magic, kMagic, 8) == 0, where,
              "not a pcmdm dataset file (bad magic); create one with `pcmdm prepare`");
  const uint32_t version = read_value<uint32_t>(in);
  read_value<uint32_t>(in);  // reserved
  const uint64_t json_size = read_value<uint64_t>(in);
  check_input(version == kDatasetFormatVersion, where,
              "dataset format version " + std::to_string(version) + ", this build reads version " +
                  std::to_string(kDatasetFormatVersion) + "; re-run `pcmdm prepare`");
  check_input(json_size <= size - kHeaderBytes && size - kHeaderBytes - json_size >= 8, where,
              "truncated: metadata size exceeds the file size");
  std::string text(size_t(json_size), '\0');
  in.read(text.data(), text.size());
  json meta;
  try {
    meta = json::parse(text);
  } catch (const json::exception& e) {
    fail_input(where, std::string("metadata is not valid JSON: ") + e.what());
  }
  Dataset ds = dataset_from_metadata(meta, where);

  // The float section must hold exactly mean, std and every sample's frames.
  const uint64_t n_floats = read_value<uint64_t>(in);
  uint64_t expected = 2 * uint64_t(ds.dim);
  for (const auto* list : {&ds.clips, &ds.pairs})
    for (const Sample& s : *list) expected += uint64_t(s.n_frames()) * uint64_t(ds.dim);
  check_input(n_floats == expected, where,
              "float count " + std::to_string(n_floats) + " does not match the samples' frames (" +
                  std::to_string(expected) + ")");
  const uint64_t remaining = size - (kHeaderBytes + json_size + 8);
  check_input(
      remaining / 4 >= n_floats, where,
      "truncated: expected " + std::to_string(n_floats * 4) + " bytes of features, found " + std::to_string(remaining));
  check_input(remaining == n_floats * 4, where, "trailing bytes after the features");

  auto take = [&](std::vector<float>& v, size_t n, const std::string& what) {
    v.resize(n);
    in.read(reinterpret_cast<char*>(v.data()), n * sizeof(float));
    for (float x : v)
      if (!std::isfinite(x)) fail_input(where, what + " holds a non-finite value");
  };
  take(ds.mean, size_t(ds.dim), "mean");
  take(ds.std, size_t(ds.dim), "std");
  for (float x : ds.std) check_input(x > 0, where, "std holds a value <= 0");
  for (size_t i = 0; i < ds.clips.size(); ++i)
    take(ds.clips[i].features, size_t(ds.clips[i].n_frames()) * ds.dim, "clips[" + std::to_string(i) + "]");
  for (size_t i = 0; i < ds.pairs.size(); ++i)
    take(ds.pairs[i].features, size_t(ds.pairs[i].n_frames()) * ds.dim, "pairs[" + std::to_string(i) + "]");
  return ds;
}

}  // namespace

Dataset parse_dataset(const std::string& bytes, const std::string& where) {
  MemoryReader in(bytes);
  return read_dataset(in, where);
}

void save_dataset(const std::string& path, const Dataset& dataset) {
  write_file_atomic(path, serialize_dataset(dataset));
}

Dataset load_dataset(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail_input(path, "is a directory, expected a .pcd file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) {
    if (!file_exists(path)) fail_input(path, "no such file");
    fail_input(path, "cannot open for reading");
  }
  const std::streamoff size = in.tellg();
  check_input(size >= 0, path, "cannot determine the file size");
  in.seekg(0);
  FileReader reader(in, uint64_t(size), path);  // features go straight into their vectors
  return read_dataset(reader, path);
}

}  // namespace pcmdm
