#pragma once
// A stream of prompts in, one long motion out: text embeddings once per prompt, the chosen
// sampler over the chosen schedule, then features -> motion -> joint positions.
#include <cstdint>
#include <string>
#include <vector>

#include "model/motion_model.h"
#include "motion/features.h"
#include "motion/motion.h"
#include "sampling/generation_options.h"
#include "sampling/prompt.h"
#include "sampling/sampler_registry.h"
#include "sampling/guided_denoiser.h"

namespace pcmdm {

struct GeneratedMotion {
  std::vector<Prompt> prompts;
  std::vector<int> first_frames, n_frames;  // per prompt
  std::vector<int> windows;                 // per prompt: windows of the trained length it took
  std::vector<std::string> read_texts;      // per prompt: the words the text encoder got
  std::vector<std::string> notices;         // how unknown words were read (prompt_words.h)
  double fps = 30;
  Features features;            // unnormalised, [T, D]
  Skeleton skeleton;            // Y-up, in the skeleton's unit
  Motion motion;                // on `skeleton`
  std::vector<float> joints;    // [T, J, 3], metres, Y-up
  int64_t network_calls = 0;
};

// Frames for a prompt at the model's fps; throws BadInput when outside what the model was trained
// for (one window: the serve sessions' segments).
int frames_for(const MotionModel& model, const Prompt& prompt, int index);
// Frames for a prompt of any length from the model's shortest segment up to kMaxPromptSeconds;
// longer than the trained length is generated as several windows (segment_windows.h).
int stream_frames_for(const MotionModel& model, const Prompt& prompt, int index);
// The sampler's plan for a stream: each prompt's windows, text embedding rows left undefined.
std::vector<SegmentPlan> stream_plan(const MotionModel& model, const std::vector<Prompt>& prompts);

GeneratedMotion generate_stream(MotionModel& model, const std::vector<Prompt>& prompts,
                                const GenerationOptions& options);

// Writes joints.npy, features.npy, motion.bvh and segments.json into out_dir (atomically each).
void write_generation(const std::string& out_dir, const GeneratedMotion& g, const GenerationOptions& o);

// Turns a Z-up skeleton and motion into Y-up ones (BVH, viewers); Y-up input is returned as is.
void convert_to_y_up(Skeleton& skeleton, Motion& motion);

}  // namespace pcmdm
