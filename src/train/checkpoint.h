#pragma once
// Training checkpoints: RUN_DIR/checkpoint-<step>.safetensors, written atomically, the newest
// `keep` kept. One file holds everything a resumed run needs to continue bit for bit:
//   denoiser.*, text.*                  weights and buffers (the names MotionModel uses)
//   normalization.mean, .std            feature statistics
//   optim.<param>.exp_avg, .exp_avg_sq  AdamW moments, and optim.<param>.step (I64)
//   train.step (I64), train.rng (the trainer's xoshiro state, 4 x I64), train.seconds (F64)
// metadata: format "pcmdm-checkpoint-1", pcmdm.config (RunConfig JSON) and pcmdm.crc32, the crc32
// of every tensor's name and bytes in name order (the same checksum as model.safetensors). A
// corrupted or truncated file is refused with a message saying so.
#include <torch/torch.h>

#include <cstdint>
#include <string>
#include <vector>

#include "io/safetensors.h"
#include "train/checkpoint_integrity.h"
#include "train/adamw.h"
#include "train/train_config.h"
#include "train/train_rng.h"

namespace pcmdm {

struct TrainProgress {
  int64_t step = 0;       // optimiser steps taken
  TrainRng::State rng{};  // the trainer's generator after that step
  double seconds = 0;     // training wall time so far, over all sessions
};

std::string checkpoint_path(const std::string& run_dir, int64_t step);  // checkpoint-00001000.safetensors
// The checkpoints of a run, newest (highest step) first; files that only look alike are skipped.
std::vector<std::string> list_checkpoints(const std::string& run_dir);

// ema_denoiser / ema_text (optional): the moving average of the weights, stored as ema.denoiser.*
// and ema.text.*.
SafeTensorsFile make_checkpoint(const torch::nn::Module& denoiser, const torch::nn::Module& text,
                                const AdamW& optimizer, const TrainProgress& progress, const RunConfig& config,
                                const std::vector<float>& mean, const std::vector<float>& std,
                                const torch::nn::Module* ema_denoiser = nullptr,
                                const torch::nn::Module* ema_text = nullptr);
// Writes atomically, then deletes all but the newest `keep` checkpoints of the folder.
void write_checkpoint(const std::string& run_dir, const SafeTensorsFile& checkpoint, int64_t step, int keep);

// Reads and verifies a checkpoint (format, checksum); BadInput naming the file otherwise.
SafeTensorsFile read_checkpoint(const std::string& path);
RunConfig checkpoint_config(const SafeTensorsFile& checkpoint, const std::string& where);
// Whether a denoiser parameter (its name inside the denoiser, e.g. "correction_net.conv_out.weight")
// belongs to what a fine-tuning branch may switch on in a trained network: new weights that start
// at zero, so the network computes what it did (DenoiserConfig::time_film, learned_filter_taps,
// correction_net_width). A checkpoint without them loads; TrainOptions::freeze_trained trains only them.
bool is_branch_add(const std::string& denoiser_parameter);
// Copies weights, optimiser state and progress into place (modules keep their device).
void restore_checkpoint(const SafeTensorsFile& checkpoint, const std::string& where, torch::nn::Module& denoiser,
                        torch::nn::Module& text, AdamW& optimizer, TrainProgress& progress);
// The moving average into ema_denoiser / ema_text; false (nothing copied) when the checkpoint has
// none (a run that starts its average at a resume).
bool restore_ema(const SafeTensorsFile& checkpoint, const std::string& where, torch::nn::Module& ema_denoiser,
                 torch::nn::Module& ema_text);

}  // namespace pcmdm
