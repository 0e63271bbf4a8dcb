#pragma once
// What a sampler is told besides the model and the prompts. Plain C++ (no LibTorch).
#include <functional>

namespace pcmdm {

struct SamplerOptions {
  int transition_frames = 2;  // L_Tr (compositional), even
  int inpaint_frames = 2;     // k (inpainting)
  // Compositional + PCMDM: window i's past is the previous window's x̂_0. The authors run the
  // windows one after another inside each step so that it is this step's prediction; by default we
  // take the previous step's (blended) prediction so that all windows share one batched forward,
  // and run the first step sequentially. See docs/SAMPLERS.md.
  bool sequential_windows = false;
  std::function<void(int done, int total)> on_step;  // progress, called after every step
};

}  // namespace pcmdm
