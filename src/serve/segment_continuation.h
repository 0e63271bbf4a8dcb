#pragma once
// The streaming step: ONE new segment generated on top of the motion so far (the session canvas of
// normalised features), built from the samplers' own parts.
//   - PCMDM's past encoder sees the last h frames of the canvas (X^h), as in the autoregressive
//     sampler;
//   - Past Inpainting (Eq. 8): the new window is lengthened by k frames in front whose x̂_0 is
//     overwritten by the last k canvas frames at every step, so the join is exact;
//   - optionally the last r frames already shown are revised: the window also covers them, and at
//     every step their x̂_0 is a crossfade from the frames as they were to the new prompt's
//     prediction (the one-sided analogue of the compositional overlap, Eq. 14-16; see docs/SERVE.md).
// With r = 0 a session of appends draws the same noise in the same order as InpaintingSampler
// (k > 0) or AutoregressiveSampler (k = 0) over the whole stream, and gives the same canvas.
#include <torch/torch.h>

#include <functional>

#include "sampling/noise.h"
#include "sampling/reverse_process.h"
#include "sampling/x0_predictor.h"

namespace pcmdm {

struct ContinuationOptions {
  bool use_past = true;    // condition the past encoder on X^h (ignored by an MDM network)
  int inpaint_frames = 2;  // k; 0 = no inpainting
  int revise_frames = 0;   // r; frames at the end of the canvas that the new segment may revise
};

struct Continuation {
  torch::Tensor canvas;            // [T - r + r + L, D]: the old canvas, its last r frames revised, then L new
  int first_changed_frame = 0;     // T - r (T for the first segment: 0)
  torch::Tensor known_frames;      // [k, D] the canvas frames inpainted from (undefined if none)
  torch::Tensor inpainted_prefix;  // [k, D] the final sample's first k frames, == known_frames (Eq. 8)
};

// `canvas`: [T, D] normalised features so far (T = 0 or undefined: the first segment, no past).
// `text_emb`: [E]. Throws BadInput when fewer than k frames would stay before the window.
Continuation continue_canvas(X0Predictor& model, const ReverseProcess& reverse, const torch::Tensor& canvas,
                             const torch::Tensor& text_emb, int n_frames, const ContinuationOptions& options,
                             NoiseSource& noise, const std::function<void()>& on_step = {});

// Crossfade weight of the new prediction at revised frame j of r: (j + 1) / (r + 1), rising from
// the frames that stay to the frames that are new.
double revision_weight(int j, int revise_frames);

}  // namespace pcmdm
