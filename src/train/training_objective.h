#pragma once
// The training objective of PCMDM on pairs (paper Eq. 7, the authors' training loop):
//   t ~ U{0..T-1}, shared by both segments of a pair
//   x0_hat^1 = Y(q(x^1_t | x^1_0), t, P^1)                 segment 1, no past
//   x0_hat^2 = Y(q(x^2_t | x^2_0), t, P^2, X^h)            X^h = last h frames of segment 1:
//              sg[x0_hat^1] (history "model", the authors') or x^1_0 (history "gt")
//   L = ||x^1_0 - x0_hat^1||^2 + ||x^2_0 - x0_hat^2||^2    each a mean over real frames and dims
// with the text embedding replaced by zeros with probability p per row (classifier-free guidance).
// MDM (past_frames = 0) sees segment 2 as one more independent segment.
#include <torch/torch.h>

#include <cstdint>

#include "diffusion/gaussian_diffusion.h"
#include "model/denoiser.h"
#include "text/builtin_text_encoder.h"
#include "train/geometric_loss.h"
#include "train/train_config.h"
#include "train/train_rng.h"
#include "train/training_set.h"

namespace pcmdm {

// Eq. 7 on padded rows: per row, the mean of (x0_hat - x0)^2 over its real frames and all
// dimensions; then the mean over rows (MDM's masked_l2). x [B, T, D], mask [B, T] bool.
torch::Tensor masked_mse(const torch::Tensor& x0_hat, const torch::Tensor& x0, const torch::Tensor& mask);

// The last h real frames of each row: x [B, T, D], lengths [B] (each >= h) -> [B, h, D].
torch::Tensor last_frames(const torch::Tensor& x, const torch::Tensor& lengths, int64_t h);

// Classifier-free guidance training: rows with keep[b] = false get an all-zero text embedding.
torch::Tensor drop_text(const torch::Tensor& text_emb, const torch::Tensor& keep);

// The randomness of one training step, all drawn from the trainer's own generator.
struct StepDraws {
  torch::Tensor t;                 // [B] int64 in 0..T-1, one per row, shared by its two segments
  torch::Tensor keep_text_first;   // [B] bool, false with probability text_drop_prob
  torch::Tensor keep_text_second;  // [P] bool, the same for segment 2 (independent draws)
  uint64_t torch_seed = 0;         // seeds torch's generators for this step's noise and dropout
  // The diffusion noise of each segment, shaped as its x0; undefined: drawn from torch's generator
  // inside pair_objective (data-parallel ranks pass their slice of the global batch's noise).
  torch::Tensor noise_first, noise_second;
  // History augmentation (undefined when off): segment 2 of pair i takes its past from pair
  // past_source[i]'s segment 1 (i itself = no swap), or trains with no past where has_past[i] is false.
  torch::Tensor past_source, has_past;  // [P] int64, [P] bool
};
// swap_prob / drop_prob > 0 draw the history augmentation; at 0 nothing more is drawn, so the
// draws (and every earlier run) stay as they were.
StepDraws draw_step(TrainRng& rng, int64_t rows, int64_t pair_rows, int num_timesteps, double text_drop_prob,
                    double history_swap_prob = 0.0, double history_drop_prob = 0.0);

struct ObjectiveTerms {
  torch::Tensor loss;           // first + second (a scalar)
  torch::Tensor first, second;  // the two Eq. 7 terms; second is 0 without pair rows
  torch::Tensor past;           // [P, h, D] what segment 2 was conditioned on (undefined for MDM)
  torch::Tensor text_first;     // [B, text_dim] the text embeddings segment 1 saw (after dropout)
  torch::Tensor x0_mse;         // the Eq. 7 part of `loss` (first + second), before any weighting
  GeometricTerms geometric;     // summed over both segments (zeros when off)
};

// What a step optimises beyond plain Eq. 7 (all off by default: the authors' objective).
struct ObjectiveOptions {
  HistorySource history = HistorySource::Model;
  double min_snr_gamma = 0.0;                     // per-row weight min(SNR_t, gamma) / gamma on Eq. 7
  const FeatureKinematics* kinematics = nullptr;  // needed when `geometric` has a weight
  GeometricWeights geometric;
};

// One evaluation of the objective. Draws the diffusion noise from torch's generator (seed it
// with draws.torch_seed first for reproducible steps). Everything must be on the modules' device.
ObjectiveTerms pair_objective(DenoiserImpl& denoiser, BuiltinTextEncoderImpl& text_encoder,
                              const GaussianDiffusion& diffusion, const TrainBatch& batch, const StepDraws& draws,
                              const ObjectiveOptions& options);
inline ObjectiveTerms pair_objective(DenoiserImpl& denoiser, BuiltinTextEncoderImpl& text_encoder,
                                     const GaussianDiffusion& diffusion, const TrainBatch& batch,
                                     const StepDraws& draws, HistorySource history) {
  ObjectiveOptions o;
  o.history = history;
  return pair_objective(denoiser, text_encoder, diffusion, batch, draws, o);
}

// Eq. 7 with a weight per row: sum_b w_b mse_b / B (w undefined = plain masked_mse).
torch::Tensor weighted_masked_mse(const torch::Tensor& x0_hat, const torch::Tensor& x0, const torch::Tensor& mask,
                                  const torch::Tensor& row_weights);
// min-SNR-gamma for x0-prediction (Hang et al. 2023, Sec. 3.4): the x0 loss of Eq. 7 weighted by
// min(SNR_t, gamma), SNR_t = abar_t / (1 - abar_t), divided by gamma so that the clean end keeps
// weight 1 (a constant factor, which Adam does not see). [B] float on t's device.
torch::Tensor min_snr_weights(const GaussianDiffusion& diffusion, const torch::Tensor& t, double gamma);

}  // namespace pcmdm
