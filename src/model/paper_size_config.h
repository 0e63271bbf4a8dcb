#pragma once
// The paper's denoiser size (Sec. 5: 8 layers, 4 heads, feed-forward 1024) at latent 256, or at the
// authors' 512, with h = 5 past frames, CLIP ViT-B/32's 512-d text embedding and Bandai's 129
// features (21 joints): the models `pcmdm bench` and bench/profile_forward.cpp time.
#include "model/denoiser.h"

namespace pcmdm {

inline DenoiserConfig paper_size_config(int latent_dim) {
  DenoiserConfig c;
  c.latent_dim = latent_dim;
  c.num_layers = 8;
  c.ff_dim = 1024;
  c.num_heads = 4;
  c.past_frames = 5;
  c.text_dim = 512;
  c.feature_dim = 129;
  c.validate("paper-size denoiser (latent " + std::to_string(latent_dim) + ")");
  return c;
}

}  // namespace pcmdm
