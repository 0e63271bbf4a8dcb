// The BABEL pair builder on small hand-made label sets, parsing of BABEL-format JSON, and one
// end-to-end run on the real AMASS sample.
#include "data/babel.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <tuple>

#include "data/dataset_file.h"
#include "data/prepare.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

// At 10 fps, seconds * 10 = frames: easy to read.
BabelLabel label(const std::string& name, double start, double end, const std::string& raw = "") {
  return {name, raw, start, end};
}
BabelPlan plan(const std::vector<BabelLabel>& labels, int n_frames = 1000, int min_len = 5, int max_len = 90) {
  return plan_babel_sequence(labels, 10.0, n_frames, min_len, max_len);
}
void expect_pair(const BabelPair& p, int a_first, int a_n, int b_n, const std::string& a_text,
                 const std::string& b_text) {
  EXPECT_EQ(p.a.first, a_first);
  EXPECT_EQ(p.a.n_frames, a_n);
  EXPECT_EQ(p.b.first, a_first + a_n);
  EXPECT_EQ(p.b.n_frames, b_n);
  EXPECT_EQ(p.a.texts[0], a_text);
  EXPECT_EQ(p.b.texts[0], b_text);
}

TEST(Babel, TouchingSegmentsPairInStartOrder) {
  // Given out of order: "sit" (3..5 s) touches "walk" (0..3 s) at frame 30.
  const BabelPlan p = plan({label("sit down", 3, 5), label("walk", 0, 3, "Walk Forward")});
  ASSERT_EQ(p.pairs.size(), 1u);
  expect_pair(p.pairs[0], 0, 30, 20, "walk", "sit down");
  EXPECT_EQ(p.pairs[0].a.texts, (std::vector<std::string>{"walk", "walk forward"}));
  EXPECT_FALSE(p.pairs[0].through_transition);
  ASSERT_EQ(p.segments.size(), 2u);
  EXPECT_EQ(p.segments[0].texts[0], "walk");  // sorted by start
}

TEST(Babel, OverlapIsSplitAtItsMidpoint) {
  // walk 0..40, wave 30..60: overlap 30..40, cut at 35.
  const BabelPlan p = plan({label("walk", 0, 4), label("wave", 3, 6)});
  ASSERT_EQ(p.pairs.size(), 1u);
  expect_pair(p.pairs[0], 0, 35, 25, "walk", "wave");
}

TEST(Babel, GapsContainmentAndPosesGiveNoPair) {
  EXPECT_TRUE(plan({label("walk", 0, 3), label("sit", 3.5, 6)}).pairs.empty());  // gap
  EXPECT_TRUE(plan({label("walk", 0, 6), label("wave", 2, 4)}).pairs.empty());   // contained
  const BabelPlan poses = plan({label("t-pose", 0, 2), label("walk", 2, 5), label("A Pose", 5, 7)});
  EXPECT_TRUE(poses.pairs.empty());
  ASSERT_EQ(poses.segments.size(), 1u);
  EXPECT_EQ(poses.segments[0].texts[0], "walk");
  EXPECT_TRUE(is_pose_label(" T pose"));
  EXPECT_TRUE(is_pose_label("apose"));
  EXPECT_FALSE(is_pose_label("pose"));
}

TEST(Babel, TransitionBetweenTwoSegmentsMakesATriple) {
  // walk 0..30, transition 28..40, sit 38..70: walk up to the transition, then transition + sit.
  const BabelPlan p = plan({label("walk", 0, 3), label("transition", 2.8, 4), label("sit", 3.8, 7)});
  ASSERT_EQ(p.pairs.size(), 1u);
  expect_pair(p.pairs[0], 0, 28, 42, "walk", "sit");
  EXPECT_TRUE(p.pairs[0].through_transition);
  EXPECT_EQ(p.segments.size(), 2u);  // transitions are no single segments
}

TEST(Babel, TransitionWhoseNeighboursOverlapSplitsTheirOverlap) {
  // walk 0..40, transition 30..45, sit 35..70: walk and sit overlap 35..40 -> cut at 37.
  const BabelPlan p = plan({label("walk", 0, 4), label("transition", 3, 4.5), label("sit", 3.5, 7)});
  ASSERT_EQ(p.pairs.size(), 1u);  // the direct pair and the triple are the same cut: kept once
  expect_pair(p.pairs[0], 0, 37, 33, "walk", "sit");
}

TEST(Babel, PartsOutsideTheLengthLimitsAreDropped) {
  // walk 0..100 frames is longer than max_len 90; wave 100..104 is shorter than min_len 5.
  EXPECT_TRUE(plan({label("walk", 0, 10), label("sit", 10, 15)}).pairs.empty());
  EXPECT_TRUE(plan({label("walk", 0, 5), label("wave", 5, 5.4)}).pairs.empty());
  EXPECT_EQ(plan({label("walk", 0, 9), label("sit", 9, 18)}).pairs.size(), 1u);  // 90 + 90 is fine
  // Segments are clipped to the motion's length.
  const BabelPlan clipped = plan({label("walk", 0, 3), label("sit", 3, 9)}, 50);
  ASSERT_EQ(clipped.pairs.size(), 1u);
  EXPECT_EQ(clipped.pairs[0].b.n_frames, 20);
}

TEST(Babel, EverySegmentPairsWithEachNeighbour) {
  const BabelPlan p = plan({label("a", 0, 2), label("b", 2, 4), label("c", 4, 6), label("d", 3, 7)});
  // a-b, b-d (d starts inside b: cut at 35), b-c; c lies inside d, so c and d make no pair.
  // Sorted by start, d (30..70) comes before c (40..60).
  ASSERT_EQ(p.pairs.size(), 3u);
  expect_pair(p.pairs[0], 0, 20, 20, "a", "b");
  expect_pair(p.pairs[1], 20, 15, 35, "b", "d");
  expect_pair(p.pairs[2], 20, 20, 20, "b", "c");
}

const char* kBabelJson = R"({
  "12": {"babel_sid": 12, "feat_p": "CMU/CMU/01/sample_poses.npz", "dur": 4.16,
         "seq_ann": {"labels": [{"proc_label": "walk"}]},
         "frame_ann": {"labels": [
            {"proc_label": "walk", "raw_label": "walking forward", "act_cat": ["walk"], "seg_id": "x", "start_t": 0.0, "end_t": 2.0},
            {"proc_label": "transition", "raw_label": "transition", "act_cat": ["transition"], "seg_id": "y", "start_t": 1.9, "end_t": 2.3},
            {"proc_label": "turn", "raw_label": "turn around", "act_cat": ["turn"], "seg_id": "z", "start_t": 2.2, "end_t": 4.1},
            {"proc_label": "t-pose", "raw_label": "t pose", "act_cat": ["t-pose"], "seg_id": "w", "start_t": 0.0, "end_t": 0.2}]}},
  "13": {"babel_sid": 13, "feat_p": "missing/file.npz", "dur": 3.0, "seq_ann": null,
         "frame_ann": {"labels": [{"proc_label": "jump", "start_t": 0.0, "end_t": 1.0},
                                  {"proc_label": "run", "start_t": 1.0, "end_t": 2.0}]}},
  "14": {"babel_sid": 14, "feat_p": "x.npz", "dur": 3.0, "seq_ann": {"labels": []}, "frame_ann": null},
  "15": {"babel_sid": 15, "dur": 3.0},
  "16": {"babel_sid": 16, "feat_p": "y.npz", "frame_ann": {"labels": [{"proc_label": "run", "start_t": 2.0, "end_t": 1.0}]}}
})";

TEST(Babel, ParsesBabelJsonAndReportsMalformedEntries) {
  BabelParseReport report;
  const auto seqs = parse_babel_json(kBabelJson, "train.json", &report);
  ASSERT_EQ(seqs.size(), 4u);  // "15" has no feat_p
  EXPECT_EQ(seqs[0].id, "12");
  EXPECT_EQ(seqs[0].feat_p, "CMU/CMU/01/sample_poses.npz");
  EXPECT_DOUBLE_EQ(seqs[0].duration, 4.16);
  ASSERT_EQ(seqs[0].labels.size(), 4u);
  EXPECT_EQ(seqs[0].labels[2].raw_label, "turn around");
  EXPECT_DOUBLE_EQ(seqs[0].labels[1].start_t, 1.9);
  EXPECT_FALSE(seqs[2].has_frame_labels);
  EXPECT_TRUE(seqs[3].labels.empty());  // end before start
  EXPECT_EQ(report.skipped.size(), 2u);
  EXPECT_THROW(parse_babel_json("[1, 2]", "train.json"), Error);
  EXPECT_THROW(parse_babel_json("{\"a\": ", "train.json"), Error);
}

// Size limits (found by fuzzing the planner): 400 overlapping labels, every other one a
// transition, made O(labels^3) candidate pairs that were all kept in memory before filtering
// (a 25 KB train.json took 450 MB). Candidates are now filtered as they are made; the pairs kept
// are the same.
TEST(Babel, ManyOverlappingLabelsGiveOnlyFittingDistinctPairs) {
  std::vector<BabelLabel> labels;
  for (int i = 0; i < 400; ++i) labels.push_back(label(i % 2 ? "transition" : "walk", i * 0.2, i * 0.2 + 3));
  const BabelPlan p = plan(labels, 2000, 5, 40);
  std::set<std::tuple<int, int, int>> seen;
  for (const BabelPair& pair : p.pairs) {
    EXPECT_TRUE(pair.a.n_frames >= 5 && pair.a.n_frames <= 40 && pair.b.n_frames >= 5 && pair.b.n_frames <= 40);
    EXPECT_EQ(pair.b.first, pair.a.first + pair.a.n_frames);
    EXPECT_TRUE(seen.insert({pair.a.first, pair.a.n_frames, pair.b.n_frames}).second);
  }
  EXPECT_GT(p.pairs.size(), 100u);
}

TEST(Babel, SequenceWithMoreThanAThousandLabelsIsSkippedAndReported) {
  std::string labels;
  for (int i = 0; i < 1001; ++i)
    labels += std::string(i ? "," : "") + R"({"proc_label": "walk", "start_t": 0, "end_t": 1})";
  BabelParseReport report;
  const auto seqs = parse_babel_json(R"({"7": {"feat_p": "a.npz", "frame_ann": {"labels": [)" + labels + "]}}}",
                                     "train.json", &report);
  EXPECT_TRUE(seqs.empty());
  ASSERT_EQ(report.skipped.size(), 1u);
  EXPECT_NE(report.skipped[0].find("more than 1000 frame labels"), std::string::npos);
}

TEST(Babel, PreparesADatasetFromTheRealAmassSample) {
  PCMDM_REQUIRE_SHARED(shared, "data/amass_sample/amass_sample.npz");
  if (!file_exists(shared)) GTEST_SKIP() << shared << " not found";
  const std::string dir = testing::make_temp_dir("babel");
  std::filesystem::create_directories(dir + "/CMU/01");
  std::filesystem::remove(dir + "/CMU/01/sample_poses.npz");
  std::filesystem::create_symlink(shared, dir + "/CMU/01/sample_poses.npz");  // feat_p minus "CMU/"
  write_file_atomic(dir + "/train.json", kBabelJson);

  PrepareOptions opt;
  const Dataset ds = prepare_dataset("babel", dir, opt);
  EXPECT_EQ(ds.skeleton.n_joints(), 22);
  EXPECT_EQ(ds.dim, 135);
  EXPECT_EQ(ds.feature_options.heading, HeadingMode::Reference);
  EXPECT_TRUE(ds.feature_options.add_quarter_turn);
  EXPECT_EQ(ds.eval_split, Split::Val);
  ASSERT_EQ(ds.sources.size(), 1u);  // 500 frames at 120 fps -> 125 at 30 fps
  EXPECT_EQ(ds.sources[0].n_frames, 125);
  // walk [0, 60), transition [57, 69), turn [66, 123): walk up to 57, then 57..123.
  ASSERT_EQ(ds.pairs.size(), 1u);
  EXPECT_EQ(ds.pairs[0].first_frame, 0);
  EXPECT_EQ(ds.pairs[0].segments[0].n_frames, 57);
  EXPECT_EQ(ds.pairs[0].segments[1].n_frames, 66);
  EXPECT_EQ(ds.pairs[0].segments[1].texts[0], "turn");
  ASSERT_EQ(ds.clips.size(), 2u);  // walk (60) and turn (57); the t-pose and transition are no clips
  EXPECT_EQ(ds.clips[1].first_frame, 66);
  EXPECT_EQ(ds.pairs[0].features.size(), size_t(123) * 135);
  // The missing AMASS file of sequence 13 and the entries without feat_p / frame_ann are reported.
  std::string all;
  for (const auto& w : ds.warnings) all += w + "\n";
  EXPECT_NE(all.find("missing/file.npz"), std::string::npos) << all;
  EXPECT_NE(all.find("without frame_ann"), std::string::npos) << all;

  const std::string pcd = dir + "/babel.pcd";
  save_dataset(pcd, ds);
  const Dataset back = load_dataset(pcd);
  EXPECT_EQ(back.pairs[0].features, ds.pairs[0].features);
  std::filesystem::remove_all(dir);
}

TEST(Babel, RootWithoutAnnotationsIsBadInput) {
  const std::string dir = testing::make_temp_dir("babel-empty");
  EXPECT_THROW(prepare_dataset("babel", dir, {}), Error);
  EXPECT_THROW(prepare_dataset("babel", dir + "/nope", {}), Error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pcmdm
