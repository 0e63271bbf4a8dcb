#pragma once
// The training loop (docs/TRAINING.md): batches of the train split, the pair objective of
// Eq. 7 (train/training_objective.h), AdamW, checkpoints, the loss log, and the model folder that
// `pcmdm generate --model RUN_DIR` loads. A run folder holds:
//   run.json                          the RunConfig
//   checkpoint-<step>.safetensors     the newest two (train/checkpoint.h)
//   model.json, model.safetensors     the model as of the newest checkpoint (MotionModel)
//   loss.csv, loss.png                the loss log and its curve (train/loss_log.h)
// Deterministic on the CPU: with the same seed, a run resumed from a checkpoint ends with the
// same parameters, bit for bit, as one that was never interrupted.
// Data-parallel (train/distributed.h, train/batch_shard.h): with a group of W ranks each computes
// its B/W rows of the same global batch, gradients are averaged, and the run matches one process
// on batch B to float precision; rank 0 alone writes the run folder.
#include <torch/torch.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "data/dataset.h"
#include "diffusion/gaussian_diffusion.h"
#include "model/denoiser.h"
#include "text/builtin_text_encoder.h"
#include "train/adamw.h"
#include "train/checkpoint.h"
#include "train/geometric_loss.h"
#include "train/loss_log.h"
#include "train/train_config.h"
#include "train/training_objective.h"
#include "train/training_set.h"

namespace pcmdm {

class DataParallelGroup;

// The config a run on `dataset` trains with: feature_dim from the data, text_dim from the text
// encoder, the vocabulary of all the dataset's texts, and the data's identity in `data`. Throws
// BadInput for a config that cannot train on this data (e.g. max_frames below the data's max_len).
RunConfig make_run_config(const Dataset& dataset, RunConfig base, const std::string& data_file);
std::string dataset_fingerprint(const Dataset& dataset);  // crc32 of statistics, sizes, sources

struct TrainCallbacks {
  std::function<void(const LossRecord&, double steps_per_second)> on_step;
  std::function<void(const std::string&)> on_message;  // checkpoint fall-backs and the like
  std::function<bool()> stop_requested;                // polled between steps (Ctrl-C)
  // Tests: replaces the loss of step `step` (1-based) before it is checked, e.g. by a NaN.
  std::function<torch::Tensor(const torch::Tensor& loss, int64_t step)> transform_loss;
};

struct TrainResult {
  enum class Status { Finished, Interrupted, NonFinite };
  Status status = Status::Finished;
  int64_t step = 0;        // steps done and saved (NonFinite: the last good step)
  double recent_loss = 0;  // mean loss of the last (up to 100) steps of this session
  std::string message;
};

class Trainer {
 public:
  // `config` as from make_run_config. The dataset is not referenced after construction.
  // `group` (not owned; null for one process): config.train.batch_size is then the global batch,
  // a multiple of the world size.
  Trainer(const Dataset& dataset, RunConfig config, std::string run_dir, torch::Device device,
          DataParallelGroup* group = nullptr);

  // A new run: refuses a folder that already holds one; writes run.json.
  void start();
  // Continues from the newest checkpoint that verifies; a corrupted or truncated one is reported
  // through `on_message` and the previous one used. BadInput when none is usable.
  // In a group only rank 0 touches the run folder; both calls end with every rank holding rank
  // 0's weights, optimiser state and progress.
  void resume(const std::function<void(const std::string&)>& on_message = {});

  // Trains until config.train.steps (saving every save_every steps and at the end), a stop
  // request (saves, then Interrupted) or a non-finite loss (NonFinite; nothing is saved, so the
  // last good checkpoint stays the newest).
  TrainResult run(const TrainCallbacks& callbacks = {});

  int64_t step() const { return progress_.step; }
  const RunConfig& config() const { return config_; }
  const TrainingSet& training_set() const { return training_set_; }
  DenoiserImpl& denoiser() { return *denoiser_; }
  BuiltinTextEncoderImpl& text_encoder() { return *text_; }
  AdamW& optimizer() { return *optimizer_; }
  void save();        // a checkpoint at the current step, the model folder, loss.csv and loss.png
  void save_model();  // the model folder (the moving average when there is one), loss.png, val.png
  // The validation measures (val.csv) on the fixed validation set; empty without a val split.
  ValidationRecord validate();
  bool has_ema() const { return bool(ema_denoiser_); }
  // The moving average starts again from the live weights (after resume(), before run()): for a
  // branch whose parameterisation changed (e.g. the denoiser's input skip switched on), where an
  // average that still holds the old regime's weights is neither model. BadInput without an average.
  void restart_ema();

 private:
  torch::Tensor step_loss(const TrainCallbacks& callbacks, int64_t step);
  torch::Tensor shard_loss();  // this rank's share of the global batch's loss
  ObjectiveOptions objective_options() const;
  void update_ema(int64_t step);
  void copy_weights_to_ema();
  void freeze_at_ema();  // freeze_trained: the frozen live weights (and buffers) become the average's
  std::vector<torch::Tensor> ema_tensors() const;  // parameters then buffers, as the live modules
  double clip_gradients();                         // returns the global norm before clipping
  bool writes_files() const;                       // one process, or rank 0 of a group
  void adopt_root_state();                         // every rank: rank 0's weights, optimiser state and progress

  RunConfig config_;
  // What the saved model needs from the data set (the samples live in training_set_).
  Skeleton skeleton_;
  double fps_ = 30.0;
  FeatureOptions feature_options_;
  std::vector<float> mean_, std_;
  int min_len_ = 0, max_len_ = 0;
  std::string run_dir_;
  torch::Device device_;
  DataParallelGroup* group_ = nullptr;
  Denoiser denoiser_{nullptr};
  BuiltinTextEncoder text_{nullptr};
  Denoiser ema_denoiser_{nullptr};  // the weights' moving average (ema_decay > 0), used for sampling
  BuiltinTextEncoder ema_text_{nullptr};
  std::unique_ptr<FeatureKinematics> kinematics_;  // geometric losses and validation, metres
  std::optional<TrainBatch> val_batch_;            // fixed validation pairs, on device_
  std::vector<ValidationRecord> val_log_;
  std::optional<AdamW> optimizer_;
  GaussianDiffusion diffusion_;
  TrainingSet training_set_;
  TrainRng rng_;
  TrainProgress progress_;
  std::vector<LossRecord> log_;
};

}  // namespace pcmdm
