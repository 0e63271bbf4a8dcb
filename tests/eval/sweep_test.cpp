// `pcmdm eval --sweep`: parsing with clear errors, the knob reaching the sampler options, and a
// sweep end to end on tiny models writing its table, JSON and one figure per stream.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "eval/evaluator_training.h"
#include "eval/sweep.h"
#include "synthetic_data.h"
#include "tiny_models.h"
#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

TEST(Sweep, ParsesKnobsAndRejectsBadValues) {
  const SweepSpec s = parse_sweep("inpaint-frames=2,4,8,12", "--sweep");
  EXPECT_EQ(s.knob, "inpaint-frames");
  EXPECT_EQ(s.values, (std::vector<double>{2, 4, 8, 12}));
  EXPECT_EQ(parse_sweep("guidance=1,2.5,3", "--sweep").values, (std::vector<double>{1, 2.5, 3}));
  for (const char* bad :
       {"inpaint-frames", "frames=1,2", "inpaint-frames=", "inpaint-frames=0", "inpaint-frames=2.5",
        "transition-frames=3", "guidance=-1", "guidance=1,x", "guidance=2,2", "inpaint-frames=1,,2"}) {
    try {
      parse_sweep(bad, "--sweep");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("--sweep"), std::string::npos) << e.what();
    }
  }
}

TEST(Sweep, EachKnobSetsItsOptionAndPicksItsRows) {
  EvalOptions base;
  EXPECT_EQ(sweep_point_options(base, "inpaint-frames", 7).sampler_options.inpaint_frames, 7);
  EXPECT_EQ(sweep_point_options(base, "transition-frames", 6).sampler_options.transition_frames, 6);
  EXPECT_DOUBLE_EQ(sweep_point_options(base, "guidance", 3.5).guidance_scale, 3.5);
  EXPECT_EQ(sweep_variants({"inpaint-frames", {2}}, {}), std::vector<std::string>{"inpainting"});
  EXPECT_EQ(sweep_variants({"transition-frames", {2}}, {"base"}), std::vector<std::string>{"compositional"});
  EXPECT_EQ(sweep_variants({"guidance", {2}}, {"base", "compositional"}),
            (std::vector<std::string>{"base", "compositional"}));
}

TEST(Sweep, EndToEndOnTinyModelsWritesTableJsonAndFigures) {
  const Dataset d = testing::synthetic_dataset(2, 2, 1, 2);
  MotionModel pc = testing::tiny_model(d, 5, 2);
  const EvaluatorTrainingOptions eo = testing::tiny_evaluator_options(1);
  EvaluatorTrainer trainer(d, testing::make_temp_dir("sweep_evaluator"), eo, false);
  trainer.step();

  EvalOptions o;
  o.reps = 2, o.samples = 4, o.steps = 3, o.seed = 1;
  int64_t last_done = 0, last_total = 0;
  o.on_progress = [&](int64_t done, int64_t total, const std::string&) { last_done = done, last_total = total; };
  const SweepSpec spec = parse_sweep("transition-frames=0,2,4", "--sweep");
  const SweepResult r =
      run_sweep(trainer.evaluator(), d, paper_methods(nullptr, &pc, sweep_variants(spec, {})), o, spec);
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_EQ(last_done, last_total);
  EXPECT_EQ(last_total, 3 * 2 * 2 * 4);  // values x streams x reps x samples (one row)

  const std::string out = testing::make_temp_dir("sweep_out");
  const auto pngs = write_sweep(out, r);
  ASSERT_EQ(pngs.size(), 2u);
  for (const auto& png : pngs) EXPECT_GT(std::filesystem::file_size(png), 5000u) << png;
  const std::string md = read_file(out + "/sweep.md");
  for (const char* needle :
       {"| - | Real |", "| 0 | PCMDM + compositional |", "| 4 | PCMDM + compositional |", "td_aligned"})
    EXPECT_NE(md.find(needle), std::string::npos) << needle;
  const nlohmann::json j = nlohmann::json::parse(read_file(out + "/sweep.json"));
  EXPECT_EQ(j["knob"], "transition-frames");
  ASSERT_EQ(j["points"].size(), 3u);
  EXPECT_EQ(j["points"][2]["value"], 4);
  // The same seeds at every value: L_Tr changes the compositional rows, never the Real row.
  const auto real = [&](int i) {
    return j["points"][i]["report"]["streams"]["pairs"]["rows"][0]["metrics"]["fid"]["mean"];
  };
  EXPECT_EQ(real(0), real(2));
}

}  // namespace
}  // namespace pcmdm
