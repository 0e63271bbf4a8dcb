#pragma once
// The fixed sinusoidal position table of Vaswani et al. that the built-in text encoder and the
// evaluator's encoders add to their tokens. (The denoiser computes its own in float32 on arbitrary
// positions, timesteps included, exactly as the authors' MDM code does: see model/denoiser.cpp.)
#include <torch/torch.h>

#include <cstdint>

namespace pcmdm {

// [length, d] float: PE(i, 2k) = sin(i / 10000^(2k/d)), PE(i, 2k+1) = cos(i / 10000^(2k/d)),
// computed in double.
torch::Tensor sinusoidal_positions(int64_t length, int64_t d);

}  // namespace pcmdm
