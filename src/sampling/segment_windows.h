#pragma once
// Long segments: a prompt longer than the model's trained segment length is generated as
// consecutive windows of the same text, each no longer than that length, which the chosen sampler
// joins exactly as it joins separate prompts. Plain arithmetic; the lengths come from the model.
#include <vector>

namespace pcmdm {

// n_frames as ceil(n / max_frames) windows of near-equal length (the longer ones first), summing
// to n_frames: 600 frames at 90 -> 7 windows of 86, 86, 86, 86, 86, 85, 85.
std::vector<int> window_lengths(int n_frames, int max_frames);

}  // namespace pcmdm
