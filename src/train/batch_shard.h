#pragma once
// One rank's share of a data-parallel training step. Every rank plans the whole (global) batch
// and draws its randomness (phrasings, t, guidance dropout, diffusion noise) exactly as one
// process training on that batch would; rank r then takes rows [r B/W, (r+1) B/W). Averaging the
// ranks' gradients then gives the gradient of the one-process loss (docs/TRAINING.md):
//   L = mean over B rows of segment 1 + mean over the P pair rows of segment 2,
// so a rank weights its segment-2 mean by P_r W / P (P_r of its rows are pairs).
#include <torch/torch.h>

#include <cstdint>

#include "train/training_objective.h"
#include "train/training_set.h"

namespace pcmdm {

struct RowRange {
  int64_t begin = 0, end = 0;
};
// Rank `rank`'s rows of a global batch of `rows` (a multiple of world_size).
RowRange shard_rows(int64_t rows, int rank, int world_size);

struct StepShard {
  TrainBatch batch;          // this rank's rows (on the CPU)
  StepDraws draws;           // their t, text dropout and noise (the noise on its device)
  double second_weight = 1;  // P_r W / P, 0 without pairs
};

// `global` holds the draws of the whole batch, its noise included: noise_first [B, T1, D] and
// noise_second [P, T2, D] with T1, T2 the longest segments of the plan.
StepShard shard_step(const TrainingSet& set, const BatchPlan& plan, const StepDraws& global, int rank, int world_size);

}  // namespace pcmdm
