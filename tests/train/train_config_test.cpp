#include "train/train_config.h"

#include <gtest/gtest.h>

#include "train/trainer.h"
#include "train_test_data.h"
#include "util/error.h"

namespace pcmdm {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(TrainConfig, ShippedFlatConfigFilesAreAccepted) {
  for (const char* name : {"tiny", "small", "medium", "paper", "authors"}) {
    const std::string path = std::string(PCMDM_SOURCE_DIR) + "/configs/" + name + ".json";
    const RunConfig c = apply_config_file(RunConfig{}, read_json_file(path), path);
    EXPECT_GT(c.denoiser.latent_dim, 0) << name;
  }
  const std::string tiny = std::string(PCMDM_SOURCE_DIR) + "/configs/tiny.json";
  EXPECT_EQ(apply_config_file(RunConfig{}, read_json_file(tiny), tiny).denoiser.latent_dim, 64);
}

TEST(TrainConfig, NestedConfigSetsEachPart) {
  const nlohmann::json j = {{"_comment", "x"},
                            {"denoiser", {{"latent_dim", 96}, {"num_heads", 4}}},
                            {"text_encoder", {{"dim", 48}}},
                            {"train", {{"batch_size", 7}, {"history", "gt"}, {"samples", "both"}}}};
  const RunConfig c = apply_config_file(RunConfig{}, j, "cfg.json");
  EXPECT_EQ(c.denoiser.latent_dim, 96);
  EXPECT_EQ(c.text_encoder.dim, 48);
  EXPECT_EQ(c.train.batch_size, 7);
  EXPECT_EQ(c.train.history, HistorySource::GroundTruth);
  EXPECT_EQ(c.train.samples, SampleSource::Both);
  EXPECT_EQ(c.train.lr, 1e-4);  // untouched default
}

TEST(TrainConfig, BadConfigsAreNamedClearly) {
  EXPECT_NE(error_of([] {
              apply_config_file(RunConfig{}, {{"latent_dimm", 4}}, "c.json");
            }).find("c.json: unknown key \"latent_dimm\""),
            std::string::npos);
  EXPECT_NE(error_of([] {
              apply_config_file(RunConfig{}, {{"train", {{"lr", -1}}}}, "c.json");
            }).find("learning rate"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              apply_config_file(RunConfig{}, {{"train", {{"history", "past"}}}}, "c.json");
            }).find("unknown history source 'past'"),
            std::string::npos);
  EXPECT_NE(error_of([] { read_json_file("/nonexistent/cfg.json"); }).find("/nonexistent/cfg.json"), std::string::npos);
}

TEST(TrainConfig, RunConfigRoundTripsThroughJson) {
  const Dataset data = testing::synthetic_dataset();
  const RunConfig c = make_run_config(data, testing::tiny_run_config(), "d.pcd");
  EXPECT_EQ(c.denoiser.feature_dim, data.dim);
  EXPECT_EQ(c.denoiser.text_dim, c.text_encoder.dim);
  EXPECT_TRUE(c.vocabulary.knows("forward") && c.vocabulary.knows("motion"));
  const RunConfig back = RunConfig::from_json(c.to_json(), "run.json");
  EXPECT_EQ(back.to_json(), c.to_json());
  EXPECT_EQ(resume_conflict(c, back), "");
}

TEST(TrainConfig, ResumeMayExtendStepsButNotChangeTheRun) {
  const Dataset data = testing::synthetic_dataset();
  const RunConfig c = make_run_config(data, testing::tiny_run_config(), "d.pcd");
  RunConfig longer = c;
  longer.train.steps *= 3;
  longer.train.save_every = 7;
  EXPECT_EQ(resume_conflict(c, longer), "");
  RunConfig arch = c;
  arch.denoiser.past_frames = 0;
  EXPECT_EQ(resume_conflict(c, arch),
            "denoiser config \"past_frames\" differs: the run has 5, this command asks for 0");
  RunConfig history = c;
  history.train.history = HistorySource::GroundTruth;
  EXPECT_EQ(resume_conflict(c, history),
            "training option \"history\" differs: the run has \"model\", this command asks for \"gt\"");
  RunConfig data2 = c;
  data2.data["fingerprint"] = "00000000";
  EXPECT_NE(resume_conflict(c, data2).find("data set \"fingerprint\" differs"), std::string::npos);
}

TEST(TrainConfig, ConfigThatCannotHoldTheDataIsRefused) {
  const Dataset data = testing::synthetic_dataset();
  RunConfig c = testing::tiny_run_config();
  c.denoiser.max_frames = 20;  // the data has segments of up to 24 frames
  EXPECT_NE(error_of([&] { make_run_config(data, c, "d.pcd"); }).find("max_frames 20"), std::string::npos);
}

}  // namespace
}  // namespace pcmdm
