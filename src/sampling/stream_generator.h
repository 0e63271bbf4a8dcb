#pragma once
// A stream of prompts in, one long motion out: text embeddings once per prompt, the chosen
// sampler over the chosen schedule, then the canvas decoded (export/decoded_motion.h).
#include <cstdint>
#include <string>
#include <vector>

#include "export/decoded_motion.h"
#include "model/motion_model.h"
#include "motion/features.h"
#include "motion/motion.h"
#include "sampling/generation_options.h"
#include "sampling/prompt.h"
#include "sampling/sampler_registry.h"
#include "sampling/guided_denoiser.h"

namespace pcmdm {

struct GeneratedMotion : DecodedMotion {
  std::vector<Prompt> prompts;
  std::vector<int> first_frames, n_frames;  // per prompt
  std::vector<int> windows;                 // per prompt: windows of the trained length it took
  std::vector<std::string> read_texts;      // per prompt: the words the text encoder got
  std::vector<std::string> notices;         // how unknown words were read (prompt_words.h)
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

// The canvas [T, D] of normalised features as one decoded clip.
DecodedMotion decode_canvas(const MotionModel& model, const torch::Tensor& canvas);

// Writes every export format (export/motion_files.h) and segments.json, the record of the
// prompts and settings, into out_dir (atomically each).
void write_generation(const std::string& out_dir, const GeneratedMotion& g, const GenerationOptions& o);

}  // namespace pcmdm
