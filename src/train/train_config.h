#pragma once
// Everything that defines a training run (docs/TRAINING.md, paper Eq. 7): the denoiser, the
// built-in text encoder and its vocabulary, and the optimisation settings. Stored as RUN_DIR/run.json
// and in every checkpoint's metadata, so a resumed run continues the same run.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/denoiser.h"
#include "text/builtin_text_encoder.h"
#include "text/word_tokenizer.h"
#include "util/json_file.h"  // read_json_file, for the config files

namespace pcmdm {

// Where segment 2's past frames X^h come from in training.
enum class HistorySource {
  Model,        // the model's own (detached) x0 prediction of segment 1: the authors' choice
  GroundTruth,  // the real last h frames of segment 1
};
// What the batches are drawn from.
enum class SampleSource { Clips, Pairs, Both };

const char* history_name(HistorySource h);  // "model", "gt"
HistorySource parse_history(const std::string& name, const std::string& where);
const char* samples_name(SampleSource s);  // "clips", "pairs", "both"
SampleSource parse_samples(const std::string& name, const std::string& where);

struct TrainOptions {
  int64_t steps = 100000;
  int batch_size = 32;
  double lr = 1e-4;             // AdamW, constant (the authors')
  double weight_decay = 0.0;    // the authors'
  double grad_clip = 0.0;       // max global L2 norm of the gradient; 0 = no clipping
  double text_drop_prob = 0.1;  // classifier-free guidance training: text -> zeros per sample
  HistorySource history = HistorySource::Model;
  SampleSource samples = SampleSource::Pairs;
  int num_timesteps = 1000;  // T, cosine schedule
  uint64_t seed = 0;
  int64_t save_every = 1000;  // checkpoint period in steps (and always at the end)
  int keep_checkpoints = 2;
  // The recipe beyond the authors' (docs/TRAINING.md, "Recipe"); every default is the authors' (off).
  double ema_decay = 0.0;                // exponential moving average of the weights, used for sampling; 0 = off
  int64_t warmup_steps = 0;              // the rate rises linearly from 0 to lr over these steps
  std::string lr_schedule = "constant";  // "constant" | "cosine" (lr -> min_lr at lr_decay_steps, then flat)
  int64_t lr_decay_steps = 0;
  double min_lr = 0.0;
  double lambda_pos = 0.0, lambda_vel = 0.0, lambda_fc = 0.0;  // MDM's geometric losses (train/geometric_loss.h)
  double min_snr_gamma = 0.0;      // min-SNR-gamma weighting of Eq. 7 (Hang et al. 2023); 0 = off
  double history_swap_prob = 0.0;  // segment 2's past taken from another row's segment 1
  double history_drop_prob = 0.0;  // segment 2 trained without a past
  double balance_texts = 0.0;      // rare instructions drawn more often (TrainingSet::balance_texts); 0 = off
  bool mirror = false;             // every sample also mirrored left/right, texts too (motion/mirror.h)
  // > 0: a training sample is not drawn when one of its segments holds still: its most-moving joint
  // sweeps less than this share of its take's typical (upper-quartile) sweep (the standing
  // before and after a bow, cut into windows with the bow's text; TrainingSet::leave_out_still).
  // 0 = every sample.
  double still_below = 0.0;
  // Pairs of these actions (action_of their text: "bow") are cut again so that the action's settled
  // peak falls one_shot_lead frames into segment 2, and left out when they hold no whole action
  // (TrainingSet::align_one_shot). Empty = every pair as prepared.
  std::vector<std::string> one_shot_actions;
  int one_shot_lead = 15;
  // > 0: the features are normalised with max(std, std_floor) per feature instead of the data set's
  // std, so the near-constant components of the hinge joints' rotations (std down to 3e-5) do not
  // become values of 100+ standard deviations (docs/QUALITY.md "Session 16"). The model is saved
  // with the floored std, so sampling uses it too. Part of the run: a resume may not change it.
  double std_floor = 0.0;
  // true: only the weights a branch switched on train (is_branch_add: the correction net, the learned
  // filter, time_film); the rest of the denoiser and the text encoder are set to the moving average
  // (the weights that sample; without one, they stay as stored), frozen and evaluated without dropout. For a branch
  // that adds a correction to a trained network without moving it. Needs --resume; may change at a resume.
  bool freeze_trained = false;
  int64_t val_every = 0;  // validation measures every N steps (val.csv); 0 = off

  // The learning rate at `step` (1-based) under warm-up and the schedule.
  double lr_at(int64_t step) const;

  nlohmann::json to_json() const;
  // Missing keys keep their defaults; unknown keys (except "_comments") are refused.
  static TrainOptions from_json(const nlohmann::json& j, const std::string& where);
  void validate(const std::string& where) const;
};

struct RunConfig {
  DenoiserConfig denoiser;
  BuiltinTextEncoderConfig text_encoder;
  WordTokenizer vocabulary;  // built from all the dataset's texts
  TrainOptions train;
  nlohmann::json data = nlohmann::json::object();  // {"file", "name", "fingerprint", ...}

  nlohmann::json to_json() const;
  static RunConfig from_json(const nlohmann::json& j, const std::string& where);
};

// A --config file: either flat DenoiserConfig keys (configs/*.json) or
// {"denoiser": {...}, "text_encoder": {...}, "train": {...}} (each part optional). The parts
// present replace the matching parts of `base`; feature_dim and text_dim are set by the trainer.
RunConfig apply_config_file(RunConfig base, const nlohmann::json& file, const std::string& where);

// The fields of two configs that must agree for `resumed` to continue `stored`; "" when they do,
// else a sentence naming the first difference. steps, save_every, keep_checkpoints, val_every, the
// learning-rate schedule (warmup_steps, lr_schedule, lr_decay_steps, min_lr) and the loss's weights
// (min_snr_gamma, lambda_pos, lambda_vel, lambda_fc), balance_texts, mirror and freeze_trained (a
// fine-tuning branch) may change.
std::string resume_conflict(const RunConfig& stored, const RunConfig& resumed);

}  // namespace pcmdm
