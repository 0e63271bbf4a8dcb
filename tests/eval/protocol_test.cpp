// The evaluation protocol end to end on tiny random models, and its building blocks on real data
// paths (joints of features, re-canonicalised segments).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "eval/evaluator_training.h"
#include "eval/protocol.h"
#include "synthetic_data.h"
#include "tiny_models.h"
#include "test_support.h"
#include "util/atomic_file.h"

namespace pcmdm {
namespace {

TEST(EvalProtocol, MotionTrackOfFeaturesMatchesTheSourceMotionJoints) {
  const Dataset d = testing::synthetic_dataset(1, 0, 0, 0);
  const Sample& s = d.clips[0];
  const MotionTrack t =
      motion_track(d.skeleton, d.fps, std::vector<double>(s.features.begin(), s.features.end()), d.dim);
  ASSERT_EQ(t.joints.n_frames, s.n_frames());
  ASSERT_EQ(int(t.heading.size()), s.n_frames());
  // Canonicalised by frame 0: the body faces the canonical forward (+Z) there, heading 0.
  EXPECT_NEAR(t.heading[0], 0.0, 1e-5);
  // The skeleton's Spine sits 0.3 m above the root in every frame (no spine rotation in action 0).
  EXPECT_NEAR(t.joints.at(0, 3)[1] - t.joints.at(0, 0)[1], 0.3, 1e-5);
}

TEST(EvalProtocol, RecanonicalisedSegmentOfARealStreamEqualsTheClipFeatures) {
  const Dataset d = testing::synthetic_dataset(0, 0, 1, 0);
  const Sample& p = d.pairs[0];
  const int n1 = p.segments[0].n_frames, n2 = p.segments[1].n_frames;
  const std::vector<double> f(p.features.begin(), p.features.end());
  // The first segment is already canonical: unchanged (float precision of the stored features).
  const std::vector<float> first = recanonicalised_segment(d.skeleton, d.fps, d.feature_options, f, d.dim, 0, n1);
  ASSERT_EQ(first.size(), size_t(n1) * d.dim);
  for (size_t i = 0; i < first.size(); i += 7) EXPECT_NEAR(first[i], p.features[i], 1e-4) << i;
  // The second starts at rest velocity and its own heading: frame 0's planar velocity is zero.
  const std::vector<float> second = recanonicalised_segment(d.skeleton, d.fps, d.feature_options, f, d.dim, n1, n2);
  EXPECT_EQ(second[1], 0.0f);
  EXPECT_EQ(second[2], 0.0f);
}

TEST(EvalProtocol, PaperRowsFollowTheModelsGiven) {
  const Dataset d = testing::synthetic_dataset(1, 0, 0, 0);
  MotionModel mdm = testing::tiny_model(d, 0, 1), pc = testing::tiny_model(d, 5, 2);
  EXPECT_FALSE(is_pcmdm(mdm));
  EXPECT_TRUE(is_pcmdm(pc));
  const auto all = paper_methods(&mdm, &pc, {});
  ASSERT_EQ(all.size(), 6u);
  EXPECT_EQ(all[0].name, "MDM");
  EXPECT_EQ(all[0].sampler, "independent");
  EXPECT_EQ(all[3].name, "PCMDM");
  EXPECT_EQ(all[3].sampler, "autoregressive");
  EXPECT_EQ(all[5].name, "PCMDM + compositional");
  EXPECT_EQ(all[5].model, &pc);
  const auto some = paper_methods(nullptr, &pc, {"inpainting"});
  ASSERT_EQ(some.size(), 1u);
  EXPECT_EQ(some[0].name, "PCMDM + inpainting");
}

TEST(EvalProtocol, EndToEndOnTinyModelsWritesBothTablesForBothStreams) {
  const Dataset d = testing::synthetic_dataset(2, 2, 1, 2);
  MotionModel mdm = testing::tiny_model(d, 0, 1), pc = testing::tiny_model(d, 5, 2);
  const EvaluatorTrainingOptions eo = testing::tiny_evaluator_options(2);
  const std::string eval_dir = testing::make_temp_dir("eval_e2e_evaluator");
  EvaluatorTrainer trainer(d, eval_dir, eo, false);
  trainer.step(), trainer.step();

  EvalOptions o;
  o.reps = 2, o.samples = 8, o.steps = 5, o.seed = 4;
  int64_t last_done = 0, last_total = 0;
  o.on_progress = [&](int64_t done, int64_t total, const std::string&) { last_done = done, last_total = total; };
  const EvalReport report = run_evaluation(trainer.evaluator(), d, paper_methods(&mdm, &pc, {}), o);
  EXPECT_EQ(last_total, 2 * 2 * 8 * 6);  // streams x reps x samples x methods
  EXPECT_EQ(last_done, last_total);

  const std::string out = testing::make_temp_dir("eval_e2e_report");
  write_report(out, report);
  const std::string md = read_file(out + "/report.md");
  for (const char* row : {"| Real |", "| MDM |", "| MDM + inpainting |", "| MDM + compositional |", "| PCMDM |",
                          "| PCMDM + inpainting |", "| PCMDM + compositional |"})
    EXPECT_NE(md.find(row), std::string::npos) << row;
  for (const char* title : {"Stream (a)", "Stream (b)", "### Table 1", "### Table 2", "FID (segments)", "AUJ",
                            "### FID by segment", "### Mean root speed per action",
                            "### Torso motion per action", "### Body motion per action"})
    EXPECT_NE(md.find(title), std::string::npos) << title;

  const nlohmann::json j = nlohmann::json::parse(read_file(out + "/report.json"));
  for (const char* stream : {"pairs", "mixed"}) {
    const auto& rows = j["streams"][stream]["rows"];
    ASSERT_EQ(rows.size(), 7u) << stream;
    for (const auto& row : rows)
      for (const char* key :
           {"fid", "r_top1", "r_top3", "mm_dist", "diversity", "td", "td_aligned", "peak_jerk", "auj"}) {
        ASSERT_TRUE(row["metrics"].contains(key)) << stream << " " << row["method"] << " " << key;
        EXPECT_EQ(row["metrics"][key]["reps"], 2);
        EXPECT_TRUE(std::isfinite(row["metrics"][key]["mean"].get<double>()));
      }
  }
  // Both streams split the segment FID by position in the stream; pairs also score all their
  // segments (on mixed streams that is "fid" itself).
  for (const char* stream : {"pairs", "mixed"})
    for (const auto& row : j["streams"][stream]["rows"]) {
      for (const char* key : {"fid_first", "fid_second"}) {
        ASSERT_TRUE(row["metrics"].contains(key)) << stream << " " << row["method"] << " " << key;
        EXPECT_TRUE(std::isfinite(row["metrics"][key]["mean"].get<double>()));
        EXPECT_NE(row["metrics"][key]["mean"].get<double>(), row["metrics"]["fid"]["mean"].get<double>());
      }
      EXPECT_EQ(row["metrics"].contains("fid_segments"), std::string(stream) == "pairs") << stream;
    }
  // Every row measures the body's motion per action, and the real clips move.
  for (const char* stream : {"pairs", "mixed"})
    for (const auto& row : j["streams"][stream]["rows"]) {
      int actions = 0;
      for (const auto& [key, m] : row["metrics"].items())
        if (key.rfind("body_motion:", 0) == 0) {
          ++actions;
          EXPECT_TRUE(std::isfinite(m["mean"].get<double>())) << key;
          if (row["method"] == "Real") {
            EXPECT_GT(m["mean"].get<double>(), 0.0) << stream << " " << key;
          }
        }
      EXPECT_GT(actions, 0) << stream << " " << row["method"];
      int torso_actions = 0;  // the toy body's torso is its head joint
      for (const auto& [key, m] : row["metrics"].items())
        if (key.rfind("torso_motion:", 0) == 0) {
          ++torso_actions;
          EXPECT_TRUE(std::isfinite(m["mean"].get<double>())) << key;
        }
      EXPECT_EQ(torso_actions, actions) << stream << " " << row["method"];
    }
  // The real pairs are cut from one clip: their transition is one real frame step, far below a
  // random network's jump between two independently generated segments.
  const auto& pairs = j["streams"]["pairs"]["rows"];
  EXPECT_LT(pairs[0]["metrics"]["td"]["mean"].get<double>(), pairs[1]["metrics"]["td"]["mean"].get<double>());
  EXPECT_LT(pairs[0]["metrics"]["fid"]["mean"].get<double>(), pairs[1]["metrics"]["fid"]["mean"].get<double>());
}

}  // namespace
}  // namespace pcmdm
