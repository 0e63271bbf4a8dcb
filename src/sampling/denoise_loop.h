#pragma once
// The loop every sampler shares: x_T -> x_0 over the reverse process, one x̂_0 per step.
#include <functional>

#include "sampling/noise.h"
#include "sampling/reverse_process.h"
#include "sampling/x0_predictor.h"

namespace pcmdm {

// Changes x̂_0 before each step (Past Inpainting, Eq. 8b); empty = no change.
using X0Edit = std::function<void(torch::Tensor& x0_hat)>;

// Denoises a batch from input.x_t = x_T down to x_0, calling on_step after every step.
torch::Tensor denoise(X0Predictor& model, const ReverseProcess& reverse, DenoiserInput input, NoiseSource& noise,
                      const X0Edit& edit, const std::function<void()>& on_step);

// The condition of one segment: its prompt, and the past frames when the network has a past
// encoder (`past` undefined = a segment with no past: X^h = ∅).
DenoiserInput segment_input(const X0Predictor& model, torch::Tensor x_T, const torch::Tensor& text_emb,
                            const torch::Tensor& past);

}  // namespace pcmdm
