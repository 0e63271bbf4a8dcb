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

// On --resume the file is applied over the stored run: a section changes only the keys it names
// (configs/recipe-anneal.json drops the rate and keeps the moving average, losses and augmentation).
TEST(TrainConfig, ASectionOverridesOnlyTheKeysItNames) {
  RunConfig stored;
  stored.denoiser.latent_dim = 96;
  stored.train.ema_decay = 0.999;
  stored.train.lambda_vel = 300;
  stored.train.lr = 4e-4;
  const std::string anneal = std::string(PCMDM_SOURCE_DIR) + "/configs/recipe-anneal.json";
  const RunConfig c = apply_config_file(stored, read_json_file(anneal), anneal);
  EXPECT_EQ(c.train.ema_decay, 0.999);
  EXPECT_EQ(c.train.lambda_vel, 300);
  EXPECT_EQ(c.train.lr, 4e-4);
  EXPECT_EQ(c.train.lr_schedule, "cosine");
  EXPECT_EQ(c.train.min_lr, 4e-5);
  EXPECT_EQ(c.denoiser.latent_dim, 96);
  EXPECT_EQ(resume_conflict(stored, c), "");  // a schedule change is allowed on resume
  RunConfig reweighted = stored;              // so is a change of the loss's weights (a fine-tuning branch)
  reweighted.train.min_snr_gamma = 5;
  reweighted.train.lambda_fc = 600;
  reweighted.train.balance_texts = 0.5;
  reweighted.train.mirror = true;
  reweighted.train.freeze_trained = true;
  reweighted.train.still_below = 0.2;
  reweighted.train.one_shot_actions = {"bow"};
  reweighted.train.one_shot_lead = 12;
  EXPECT_EQ(resume_conflict(stored, reweighted), "");
  RunConfig skipped = stored;  // and so is the denoiser's input skip (same weights, new x0_hat)
  skipped.denoiser.input_skip = true;
  EXPECT_EQ(resume_conflict(stored, skipped), "");
  const RunConfig skip_file = apply_config_file(stored, {{"denoiser", {{"input_skip", true}}}}, "c.json");
  EXPECT_TRUE(skip_file.denoiser.input_skip);
  RunConfig blended = stored;  // likewise the Wiener blend
  blended.denoiser.skip_data_std = 0.22;
  EXPECT_EQ(resume_conflict(stored, blended), "");
  EXPECT_DOUBLE_EQ(
      apply_config_file(stored, {{"denoiser", {{"skip_data_std", 0.22}}}}, "c.json").denoiser.skip_data_std, 0.22);
  blended.denoiser.skip_smooth_frames = 3;  // and its smoothing
  EXPECT_EQ(resume_conflict(stored, blended), "");
  RunConfig film = stored;  // and switching time_film on (its new weights start at zero)
  film.denoiser.time_film = true;
  EXPECT_EQ(resume_conflict(stored, film), "");
  EXPECT_NE(resume_conflict(film, stored).find("time_film"), std::string::npos);  // not off again
  RunConfig pre_ln = stored;  // pre-LN is another layout: neither way
  pre_ln.denoiser.pre_ln = true;
  EXPECT_NE(resume_conflict(stored, pre_ln).find("pre_ln"), std::string::npos);
  EXPECT_NE(resume_conflict(pre_ln, stored).find("pre_ln"), std::string::npos);
  RunConfig faster = stored;  // the moving average's decay may change, not whether there is one
  faster.train.ema_decay = 0.99;
  EXPECT_EQ(resume_conflict(stored, faster), "");
  faster.train.ema_decay = 0.0;
  EXPECT_NE(resume_conflict(stored, faster).find("ema_decay"), std::string::npos);
  RunConfig filtered = stored;  // and the learned filter (its weights start at zero too)
  filtered.denoiser.learned_filter_taps = 5;
  EXPECT_EQ(resume_conflict(stored, filtered), "");
  EXPECT_NE(resume_conflict(filtered, stored).find("learned_filter_taps"), std::string::npos);
  RunConfig gated = filtered;  // its gate has no weights: it may change
  gated.denoiser.learned_filter_data_std = 0.22;
  EXPECT_EQ(resume_conflict(filtered, gated), "");
  EXPECT_EQ(resume_conflict(stored, gated), "");
  RunConfig timed = filtered;  // its time basis may be switched on, not off
  timed.denoiser.learned_filter_time_basis = true;
  EXPECT_EQ(resume_conflict(filtered, timed), "");
  EXPECT_NE(resume_conflict(timed, filtered).find("learned_filter_time_basis"), std::string::npos);
  RunConfig wider_filter = filtered;  // its width shapes its weights
  wider_filter.denoiser.learned_filter_taps = 7;
  EXPECT_NE(resume_conflict(filtered, wider_filter).find("learned_filter_taps"), std::string::npos);
  RunConfig corrected = stored;  // and the correction net (its output starts at zero), not off again
  corrected.denoiser.correction_net_width = 64;
  EXPECT_EQ(resume_conflict(stored, corrected), "");
  EXPECT_NE(resume_conflict(corrected, stored).find("correction_net_"), std::string::npos);
  RunConfig cut = corrected;  // its cutoff has no weights: it may change
  cut.denoiser.correction_net_max_t = 250;
  EXPECT_EQ(resume_conflict(corrected, cut), "");
  RunConfig narrower = corrected;  // its width and kernel shape its weights
  narrower.denoiser.correction_net_width = 32;
  EXPECT_NE(resume_conflict(corrected, narrower).find("correction_net_width"), std::string::npos);
  narrower = corrected;
  narrower.denoiser.correction_net_frames = 3;
  EXPECT_NE(resume_conflict(corrected, narrower).find("correction_net_frames"), std::string::npos);
  RunConfig floored = stored;  // nor a change of the normalisation's floor (the weights are tied to it)
  floored.train.std_floor = 0.01;
  EXPECT_NE(resume_conflict(stored, floored), "");
  EXPECT_DOUBLE_EQ(TrainOptions::from_json(floored.train.to_json(), "t").std_floor, 0.01);
  EXPECT_FALSE(stored.train.to_json().contains("std_floor"));  // written only when on
  nlohmann::json bad = floored.train.to_json();
  bad["std_floor"] = -1;
  EXPECT_THROW(TrainOptions::from_json(bad, "t"), Error);
  EXPECT_TRUE(TrainOptions::from_json(reweighted.train.to_json(), "t").freeze_trained);
  EXPECT_FALSE(stored.train.to_json().contains("freeze_trained"));  // written only when on
  bad = stored.train.to_json();
  bad["freeze_trained"] = 1;
  EXPECT_THROW(TrainOptions::from_json(bad, "t"), Error);
  EXPECT_DOUBLE_EQ(TrainOptions::from_json(reweighted.train.to_json(), "t").still_below, 0.2);
  EXPECT_FALSE(stored.train.to_json().contains("still_below"));  // written only when on
  for (const nlohmann::json& v : {nlohmann::json(1.0), nlohmann::json(-0.1), nlohmann::json("0.2")}) {
    bad = stored.train.to_json();
    bad["still_below"] = v;
    EXPECT_THROW(TrainOptions::from_json(bad, "t"), Error) << v.dump();
  }
  const TrainOptions one_shot = TrainOptions::from_json(reweighted.train.to_json(), "t");
  EXPECT_EQ(one_shot.one_shot_actions, std::vector<std::string>{"bow"});
  EXPECT_EQ(one_shot.one_shot_lead, 12);
  EXPECT_FALSE(stored.train.to_json().contains("one_shot_actions"));  // written only when on
  EXPECT_FALSE(stored.train.to_json().contains("one_shot_lead"));
  for (const auto& [key, v] :
       std::vector<std::pair<std::string, nlohmann::json>>{{"one_shot_actions", "bow"},
                                                           {"one_shot_actions", nlohmann::json::array({"bow", 3})},
                                                           {"one_shot_actions", nlohmann::json::array({""})},
                                                           {"one_shot_lead", 0},
                                                           {"one_shot_lead", 2.5}}) {
    bad = reweighted.train.to_json();
    bad[key] = v;
    EXPECT_THROW(TrainOptions::from_json(bad, "t"), Error) << key << " " << v.dump();
  }
  RunConfig wider = stored;  // where a shape change is not
  wider.denoiser.ff_dim *= 2;
  EXPECT_NE(resume_conflict(stored, wider).find("ff_dim"), std::string::npos);
  RunConfig resampled = stored;  // but not of what is drawn each step
  resampled.train.history_swap_prob = 0.5;
  EXPECT_NE(resume_conflict(stored, resampled).find("history_swap_prob"), std::string::npos);
  EXPECT_NEAR(c.train.lr_at(7311), 4e-5, 1e-12);
  EXPECT_NEAR(c.train.lr_at(9000), 4e-5, 1e-12);
  const RunConfig d = apply_config_file(stored, {{"denoiser", {{"num_layers", 6}}}}, "c.json");
  EXPECT_EQ(d.denoiser.latent_dim, 96);
  EXPECT_EQ(d.denoiser.num_layers, 6);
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
  const std::string not_a_bool = error_of([] {
    apply_config_file(RunConfig{}, {{"train", {{"mirror", 1}}}}, "c.json");
  });
  EXPECT_NE(not_a_bool.find("\"mirror\" must be true or false, got 1"), std::string::npos) << not_a_bool;
  EXPECT_NE(error_of([] { read_json_file("/nonexistent/cfg.json"); }).find("/nonexistent/cfg.json"), std::string::npos);
}

TEST(TrainConfig, RunConfigRoundTripsThroughJson) {
  const Dataset data = testing::synthetic_dataset();
  const RunConfig c = make_run_config(data, testing::tiny_run_config(), "d.pcd");
  EXPECT_EQ(c.denoiser.feature_dim, data.dim);
  EXPECT_EQ(c.denoiser.text_dim, c.text_encoder.dim);
  EXPECT_TRUE(c.vocabulary.knows("forward") && c.vocabulary.knows("motion"));
  Dataset sideways = data;
  sideways.pairs[0].segments[0].texts[0] = "step leftwards";
  EXPECT_FALSE(make_run_config(sideways, testing::tiny_run_config(), "d.pcd").vocabulary.knows("rightwards"));
  RunConfig mirrored_config = testing::tiny_run_config();
  mirrored_config.train.mirror = true;  // the mirror images' words are known too
  EXPECT_TRUE(make_run_config(sideways, mirrored_config, "d.pcd").vocabulary.knows("rightwards"));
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
