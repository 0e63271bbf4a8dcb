#pragma once
// A tiny randomly initialised PCMDM model (SMPL neutral skeleton, 30 fps, 0.5..2 s segments) for
// the serve tests: real network, real text encoder, real save/load, milliseconds per step.
#include <string>
#include <vector>

#include "model/motion_model.h"

namespace pcmdm::testing {

std::vector<std::string> tiny_vocabulary_texts();  // "walk forward", "turn left", ...
MotionModel tiny_model(int past_frames = 5);
// Saves tiny_model() into `dir` (model.json + model.safetensors) and returns dir.
std::string save_tiny_model(const std::string& dir, int past_frames = 5);

}  // namespace pcmdm::testing
