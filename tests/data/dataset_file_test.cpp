// The .pcd cache: round trip, normalisation statistics, and every kind of corrupt file.
#include "data/dataset_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

// Two joints (dim 15); features are filled with known numbers.
Dataset tiny_dataset() {
  Dataset ds;
  ds.name = "tiny";
  ds.fps = 30;
  ds.skeleton.names = {"root", "child"};
  ds.skeleton.parents = {-1, 0};
  ds.skeleton.offsets = {Vec3{0, 0, 0}, Vec3{0, 0.25, 0.125}};
  ds.skeleton.end_sites = {Vec3{0, 0, 0}, Vec3{0, 1, 0}};
  ds.skeleton.has_end_site = {false, true};
  ds.skeleton.up_axis = 1;
  ds.skeleton.metres_per_unit = 0.01;
  ds.dim = 15;
  ds.min_len = 2;
  ds.max_len = 4;
  auto sample = [&](Split split, std::vector<int> lengths, float base) {
    Sample s;
    s.source = "src_" + std::to_string(int(base));
    s.split = split;
    s.first_frame = 3;
    for (int n : lengths) s.segments.push_back({n, {"walk forward", "a person walks"}});
    for (int t = 0; t < s.n_frames(); ++t)
      for (int d = 0; d < ds.dim; ++d) s.features.push_back(d == 5 ? 7.f : base + float(t));  // dim 5 constant
    return s;
  };
  ds.clips = {sample(Split::Train, {2}, 0), sample(Split::Train, {2}, 10), sample(Split::Test, {3}, 100)};
  ds.pairs = {sample(Split::Val, {2, 3}, 50)};
  ds.sources = {{"src_0", Split::Train, 40}, {"src_100", Split::Test, 12}};
  ds.warnings = {"x.bvh: skipped: missing x.json"};
  compute_normalisation(ds);
  return ds;
}

TEST(DatasetFile, NormalisationUsesTrainClipsAndFloorsConstantDims) {
  const Dataset ds = tiny_dataset();
  // Train clip frames hold 0, 1, 10, 11: mean 5.5, population std sqrt(((5.5^2 + 4.5^2) * 2) / 4).
  EXPECT_FLOAT_EQ(ds.mean[0], 5.5f);
  EXPECT_FLOAT_EQ(ds.std[0], std::sqrt((5.5f * 5.5f + 4.5f * 4.5f) / 2));
  EXPECT_FLOAT_EQ(ds.mean[5], 7.f);
  EXPECT_FLOAT_EQ(ds.std[5], 1.f);
  std::vector<float> row(ds.clips[1].features.begin(), ds.clips[1].features.begin() + 15);
  ds.normalise(row.data(), 1);
  EXPECT_FLOAT_EQ(row[0], (10 - 5.5f) / ds.std[0]);
  EXPECT_FLOAT_EQ(row[5], 0.f);
  ds.denormalise(row.data(), 1);
  EXPECT_FLOAT_EQ(row[0], 10.f);
}

TEST(DatasetFile, SaveThenLoadGivesTheSameDataset) {
  const Dataset ds = tiny_dataset();
  const std::string path = testing::make_temp_dir("pcd") + "/tiny.pcd";
  save_dataset(path, ds);
  const Dataset b = load_dataset(path);
  EXPECT_EQ(b.name, "tiny");
  EXPECT_EQ(b.dim, 15);
  EXPECT_EQ(b.min_len, 2);
  EXPECT_EQ(b.max_len, 4);
  EXPECT_EQ(b.skeleton.names, ds.skeleton.names);
  EXPECT_EQ(b.skeleton.offsets, ds.skeleton.offsets);
  EXPECT_EQ(b.skeleton.end_sites, ds.skeleton.end_sites);
  EXPECT_EQ(b.skeleton.has_end_site, ds.skeleton.has_end_site);
  EXPECT_DOUBLE_EQ(b.skeleton.metres_per_unit, 0.01);
  EXPECT_EQ(b.feature_options.heading, ds.feature_options.heading);
  EXPECT_EQ(b.mean, ds.mean);
  EXPECT_EQ(b.std, ds.std);
  ASSERT_EQ(b.clips.size(), 3u);
  ASSERT_EQ(b.pairs.size(), 1u);
  EXPECT_EQ(b.clips[2].split, Split::Test);
  EXPECT_EQ(b.clips[2].features, ds.clips[2].features);
  EXPECT_EQ(b.pairs[0].segments[1].n_frames, 3);
  EXPECT_EQ(b.pairs[0].segments[1].texts[1], "a person walks");
  EXPECT_EQ(b.pairs[0].features, ds.pairs[0].features);
  EXPECT_EQ(b.pairs[0].first_frame, 3);
  EXPECT_EQ(b.sources.size(), 2u);
  EXPECT_EQ(b.warnings, ds.warnings);
  std::filesystem::remove(path);
}

TEST(DatasetFile, SummaryCountsPerSplit) {
  const Dataset ds = tiny_dataset();
  const DatasetSummary s = summarise(ds);
  EXPECT_EQ(s.per_split[int(Split::Train)].clips.count, 2);
  EXPECT_EQ(s.per_split[int(Split::Train)].clips.frames, 4);
  EXPECT_EQ(s.per_split[int(Split::Val)].pairs.count, 1);
  EXPECT_EQ(s.total.sources.frames, 52);
  EXPECT_EQ(s.vocabulary, 5);
  EXPECT_EQ(text_vocabulary(ds), (std::vector<std::string>{"a", "forward", "person", "walk", "walks"}));
  EXPECT_NE(format_summary(ds).find("train"), std::string::npos);
}

std::string corrupt_error(std::string bytes) {
  try {
    parse_dataset(bytes, "bad.pcd");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    return e.what();
  }
  ADD_FAILURE() << "expected BadInput";
  return "";
}

TEST(DatasetFile, CorruptFilesGiveBadInput) {
  const std::string good = serialize_dataset(tiny_dataset());
  uint64_t json_size;
  std::memcpy(&json_size, good.data() + 16, 8);
  const size_t json_at = 24, floats_at = 24 + json_size + 8;

  EXPECT_NE(corrupt_error("").find("bad magic"), std::string::npos);
  EXPECT_NE(corrupt_error("PCMDMDS1").find("bad magic"), std::string::npos);
  std::string s = good;
  s[0] = 'X';
  EXPECT_NE(corrupt_error(s).find("bad magic"), std::string::npos);
  s = good;
  s[8] = 9;
  EXPECT_NE(corrupt_error(s).find("format version 9"), std::string::npos);
  s = good;
  s[20] = 1;  // json size ~ 4 GiB
  EXPECT_NE(corrupt_error(s).find("truncated"), std::string::npos);
  s = good;
  s[json_at] = '[';
  EXPECT_NE(corrupt_error(s).find("metadata"), std::string::npos);
  EXPECT_NE(corrupt_error(good.substr(0, good.size() - 4)).find("truncated"), std::string::npos);
  EXPECT_NE(corrupt_error(good + "xxxx").find("trailing bytes"), std::string::npos);
  EXPECT_NE(corrupt_error(good.substr(0, floats_at - 3)).find("bad.pcd"), std::string::npos);
  s = good;
  const float nan = std::nanf("");
  std::memcpy(s.data() + floats_at + 4 * 40, &nan, 4);
  EXPECT_NE(corrupt_error(s).find("non-finite"), std::string::npos);
  s = good;
  const float zero = 0.f;
  std::memcpy(s.data() + floats_at + 4 * 15, &zero, 4);  // std[0]
  EXPECT_NE(corrupt_error(s).find("std"), std::string::npos);

  // Metadata edits: the same bytes with one field changed.
  auto with_meta = [&](const std::string& from, const std::string& to) {
    std::string meta = good.substr(json_at, json_size);
    const size_t at = meta.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    meta.replace(at, from.size(), to);
    std::string out = good.substr(0, 16);
    const uint64_t n = meta.size();
    out.append(reinterpret_cast<const char*>(&n), 8);
    return out + meta + good.substr(json_at + json_size);
  };
  EXPECT_NE(corrupt_error(with_meta("\"dim\":15", "\"dim\":16")).find("dim"), std::string::npos);
  EXPECT_NE(corrupt_error(with_meta("\"n_frames\":3", "\"n_frames\":4")).find("float count"), std::string::npos);
  EXPECT_NE(corrupt_error(with_meta("\"n_frames\":3", "\"n_frames\":-3")).find("n_frames"), std::string::npos);
  EXPECT_NE(corrupt_error(with_meta("\"split\":\"test\"", "\"split\":\"dev\"")).find("unknown split"),
            std::string::npos);
  EXPECT_NE(corrupt_error(with_meta("\"parents\":[-1,0]", "\"parents\":[-1,5]")).find("parent"), std::string::npos);
  EXPECT_NE(corrupt_error(with_meta("\"name\":\"tiny\"", "\"nom\":\"tiny\"")).find("name"), std::string::npos);
  EXPECT_NE(corrupt_error(with_meta("\"heading\":\"robust\"", "\"heading\":7")).find("heading"), std::string::npos);
}

TEST(DatasetFile, MissingFileOrDirectoryIsBadInput) {
  EXPECT_THROW(load_dataset("/nonexistent/data.pcd"), Error);
  EXPECT_THROW(load_dataset(testing::make_temp_dir("pcd-dir")), Error);
}

}  // namespace
}  // namespace pcmdm
