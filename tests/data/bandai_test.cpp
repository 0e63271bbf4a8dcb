// Bandai Namco data -> Dataset on a small subset of the real clips (skips without ../shared).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "data/prepare.h"
#include "data/windows.h"
#include "io/bvh.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

std::string bandai_root() {
  const std::string shared = testing::shared_dir();
  if (shared.empty() || !file_exists(shared + "/data/bandai/ds1/cfg/content_label.txt")) return "";
  return shared + "/data/bandai";
}

const Dataset& subset() {
  static const Dataset ds = [] {
    PrepareOptions opt;
    opt.limit = 12;
    return prepare_dataset("bandai", bandai_root(), opt);
  }();
  return ds;
}

TEST(Bandai, SubsetHasTheCollapsedSkeletonAndFeatureLayout) {
  if (bandai_root().empty()) GTEST_SKIP() << "Bandai data not found under ../shared/data/bandai";
  const Dataset& ds = subset();
  EXPECT_EQ(ds.name, "bandai");
  EXPECT_EQ(ds.skeleton.n_joints(), 21);
  EXPECT_EQ(ds.skeleton.names[0], "Hips");
  EXPECT_EQ(ds.dim, 3 + 6 * 21);
  EXPECT_EQ(ds.feature_options.heading, HeadingMode::Robust);
  EXPECT_EQ(ds.sources.size(), 12u);
  EXPECT_GT(ds.pairs.size(), ds.sources.size());  // several cut points per clip
  for (const Sample& s : ds.clips) {
    ASSERT_EQ(s.segments.size(), 1u);
    EXPECT_GE(s.n_frames(), 15);
    EXPECT_LE(s.n_frames(), 90);
    EXPECT_EQ(s.features.size(), size_t(s.n_frames()) * ds.dim);
    EXPECT_GE(s.segments[0].texts.size(), 3u);
  }
  for (const Sample& s : ds.pairs) {
    ASSERT_EQ(s.segments.size(), 2u);
    for (const Segment& g : s.segments) {
      EXPECT_GE(g.n_frames, 15);
      EXPECT_LE(g.n_frames, 90);
    }
  }
}

TEST(Bandai, ClipWithoutJsonIsAWarningNotAnError) {
  if (bandai_root().empty()) GTEST_SKIP() << "Bandai data not found under ../shared/data/bandai";
  std::string all;
  for (const auto& w : subset().warnings) all += w + "\n";
  EXPECT_NE(all.find("dataset-1_dance-long_normal_001: skipped: missing dataset-1_dance-long_normal_001.json"),
            std::string::npos)
      << all;
}

TEST(Bandai, SamplesStartCanonicalAndPairsShareTheFirstSegmentsFrame) {
  if (bandai_root().empty()) GTEST_SKIP() << "Bandai data not found under ../shared/data/bandai";
  const Dataset& ds = subset();
  const int D = ds.dim;
  for (const Sample& s : ds.clips) {
    EXPECT_EQ(s.frame(0, D)[1], 0.f);  // planar velocity of frame 0
    EXPECT_EQ(s.frame(0, D)[2], 0.f);
  }
  // Re-read one source: a pair's first segment equals that segment's features on its own (same
  // first frame); its second segment carries on in the first segment's frame (same speeds and
  // heights as on its own, but not reset to the canonical heading).
  const Sample& p = ds.pairs[1];
  std::string path;
  for (const char* part : {"/ds1/data/", "/ds2/data/"})
    if (file_exists(bandai_root() + part + p.source + ".bvh")) path = bandai_root() + part + p.source + ".bvh";
  ASSERT_FALSE(path.empty());
  const BvhClip bvh = read_bvh(path);
  const int n1 = p.segments[0].n_frames, n2 = p.segments[1].n_frames;
  const Sample alone =
      make_sample(ds.skeleton, bvh.motion, p.first_frame, {{n1, {"x"}}}, ds.feature_options, "", Split::Train);
  for (size_t i = 0; i < alone.features.size(); ++i) ASSERT_EQ(alone.features[i], p.features[i]);
  const Sample second =
      make_sample(ds.skeleton, bvh.motion, p.first_frame + n1, {{n2, {"x"}}}, ds.feature_options, "", Split::Train);
  const float* pair_second = p.frame(n1, D);
  EXPECT_EQ(second.features[1], 0.f);
  EXPECT_NEAR(std::hypot(second.features[1 + D], second.features[2 + D]),
              std::hypot(pair_second[1 + D], pair_second[2 + D]),
              1e-5);                              // the same speed in another frame
  EXPECT_EQ(pair_second[0], second.features[0]);  // root height does not depend on the heading
}

TEST(Bandai, SplitsAreDeterministicAndIndependentOfTheSubset) {
  if (bandai_root().empty()) GTEST_SKIP() << "Bandai data not found under ../shared/data/bandai";
  PrepareOptions opt;
  opt.limit = 3;
  const Dataset small = prepare_dataset("bandai", bandai_root(), opt);
  for (const Source& s : small.sources)
    for (const Source& t : subset().sources)
      if (s.name == t.name) {
        EXPECT_EQ(s.split, t.split) << s.name;
      }
  std::set<Split> seen;
  for (const Source& s : subset().sources) seen.insert(s.split);
  EXPECT_GE(seen.size(), 1u);
}

TEST(Bandai, MissingRootIsBadInput) {
  EXPECT_THROW(prepare_dataset("bandai", "/nonexistent/bandai", {}), Error);
  const std::string empty = testing::make_temp_dir("bandai-empty");
  EXPECT_THROW(prepare_dataset("bandai", empty, {}), Error);
}

TEST(Bandai, RootsJoinedKeepTheirOwnSplitsAndRefuseTheSameTakeTwice) {
  if (bandai_root().empty()) GTEST_SKIP() << "Bandai data not found under ../shared/data/bandai";
  PrepareOptions opt;
  opt.limit = 8;
  const std::string ds1 = bandai_root() + "/ds1", ds2 = bandai_root() + "/ds2";
  const Dataset a = prepare_dataset("bandai", ds1, opt), b = prepare_dataset("bandai", ds2, opt);
  const Dataset joined = merge_datasets({a, b}, {ds1, ds2});
  ASSERT_EQ(joined.sources.size(), a.sources.size() + b.sources.size());
  EXPECT_EQ(joined.clips.size(), a.clips.size() + b.clips.size());
  EXPECT_EQ(joined.pairs.size(), a.pairs.size() + b.pairs.size());
  for (size_t i = 0; i < a.sources.size(); ++i) EXPECT_EQ(joined.sources[i].split, a.sources[i].split);
  for (size_t i = 0; i < b.sources.size(); ++i)
    EXPECT_EQ(joined.sources[a.sources.size() + i].split, b.sources[i].split);
  // The statistics are those of the joined train split, not of the first root.
  EXPECT_NE(joined.mean, a.mean);
  try {
    merge_datasets({a, a}, {ds1, ds1 + "/"});
    FAIL() << "the same takes twice were accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("also in an earlier root"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pcmdm
