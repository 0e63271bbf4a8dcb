#pragma once
// The motion a client receives: the canvas of normalised features, unnormalised and inverted as
// ONE clip (a stream is canonicalised by its first frame, so appended features continue the same
// trajectory), turned Y-up, and forward kinematics to joint positions in metres.
#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/motion_model.h"
#include "sampling/stream_generator.h"

namespace pcmdm {

// canvas [T, D] normalised; segment i has prompts[i] and n_frames[i] frames, in order.
GeneratedMotion motion_from_canvas(const MotionModel& model, const torch::Tensor& canvas,
                                   const std::vector<Prompt>& prompts, const std::vector<int>& n_frames);

// {"fps", "n_frames", "n_joints", "joint_names", "parents", "segments": [{"text", "seconds",
//  "first_frame", "n_frames"}], "joints": [[[x, y, z] x J] x T]} (metres, Y-up, 0.1 mm precision).
nlohmann::json motion_json(const GeneratedMotion& g);

// One compact line, safe for any bytes in prompt texts (invalid UTF-8 is replaced).
std::string dump_json(const nlohmann::json& j);

}  // namespace pcmdm
