#include "sampling/stream_generator.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "export/motion_files.h"
#include "sampling/prompt_words.h"
#include "sampling/segment_windows.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {

namespace {

// Frames for a prompt, checked against [min_frames, max_frames] (max_frames < 0: kMaxPromptSeconds).
int checked_frames(const MotionModel& model, const Prompt& prompt, int index, int max_frames) {
  const std::string where = "prompt " + std::to_string(index + 1) + " '" + prompt.text + "'";
  check_input(prompt.text.find_first_not_of(" \t\r\n") != std::string::npos, where, "empty prompt");
  check_input(prompt.text.size() <= kMaxPromptChars, where,
              "prompt longer than " + std::to_string(kMaxPromptChars) + " characters");
  // Checked before rounding: lround of a huge or NaN product has no meaningful value.
  const bool sane = std::isfinite(prompt.seconds) && prompt.seconds > 0 && prompt.seconds <= kMaxPromptSeconds;
  const int n = sane ? int(std::lround(prompt.seconds * model.fps)) : -1;
  char range[160];
  if (max_frames < 0) {
    max_frames = int(std::floor(kMaxPromptSeconds * model.fps));
    std::snprintf(range, sizeof range, "%.2f s is outside what the model can generate (%.2f to %.0f s)", prompt.seconds,
                  model.min_frames / model.fps, kMaxPromptSeconds);
  } else {
    std::snprintf(range, sizeof range, "%.2f s is outside what the model was trained for (%.2f to %.2f s)",
                  prompt.seconds, model.min_frames / model.fps, model.max_frames / model.fps);
  }
  check_input(n >= model.min_frames && n <= max_frames, where, range);
  return n;
}

}  // namespace

int frames_for(const MotionModel& model, const Prompt& prompt, int index) {
  return checked_frames(model, prompt, index, model.max_frames);
}

int stream_frames_for(const MotionModel& model, const Prompt& prompt, int index) {
  return checked_frames(model, prompt, index, -1);
}

std::vector<SegmentPlan> stream_plan(const MotionModel& model, const std::vector<Prompt>& prompts) {
  std::vector<SegmentPlan> plan;
  for (size_t i = 0; i < prompts.size(); ++i)
    for (int n : window_lengths(stream_frames_for(model, prompts[i], int(i)), model.max_frames))
      plan.push_back({torch::Tensor(), n});
  return plan;
}

DecodedMotion decode_canvas(const MotionModel& model, const torch::Tensor& canvas) {
  const torch::Tensor unnormalised = model.unnormalize(canvas).to(torch::kCPU, torch::kFloat64).contiguous();
  Features f;
  f.n_frames = int(unnormalised.size(0));
  f.dim = int(unnormalised.size(1));
  f.values.assign(unnormalised.data_ptr<double>(), unnormalised.data_ptr<double>() + unnormalised.numel());
  return decode_features(model.skeleton, std::move(f), model.fps);
}

GeneratedMotion generate_stream(MotionModel& model, const std::vector<Prompt>& prompts,
                                const GenerationOptions& options) {
  torch::InferenceMode inference;
  check_input(!prompts.empty(), "prompts", "at least one prompt is needed");
  check_input(options.steps >= 1 && options.steps <= 1000, "--steps", "must be between 1 and 1000");
  check_input(std::isfinite(options.guidance_scale) && options.guidance_scale >= 0 && options.guidance_scale <= 20,
              "--guidance", "must be between 0 and 20");
  GeneratedMotion g;
  g.prompts = prompts;
  g.fps = model.fps;
  for (size_t i = 0; i < prompts.size(); ++i) g.n_frames.push_back(stream_frames_for(model, prompts[i], int(i)));
  StreamReading reading = read_prompt_words(model, prompts, options.strict_words);
  g.read_texts = reading.texts;
  g.notices = reading.notices;
  if (options.on_notice)
    for (const auto& n : g.notices) options.on_notice(n);
  torch::Tensor text_emb = model.text_encoder->encode(g.read_texts);  // once per prompt
  // A long prompt is several windows of its text, joined by the sampler like separate prompts.
  std::vector<SegmentPlan> plan;
  std::vector<size_t> first_window;
  for (size_t i = 0; i < prompts.size(); ++i) {
    first_window.push_back(plan.size());
    const auto lengths = window_lengths(g.n_frames[i], model.max_frames);
    g.windows.push_back(int(lengths.size()));
    for (int n : lengths) plan.push_back({text_emb[int64_t(i)], n});
  }
  check_plan(options.sampler, plan, options.sampler_options, model.config.max_frames);
  const auto window_first_frames = first_frames(plan);
  for (size_t w : first_window) g.first_frames.push_back(window_first_frames[w]);

  const torch::Device device = model.device();
  auto diffusion = GaussianDiffusion::cosine(1000, options.steps, device, options.ddim);
  std::unique_ptr<ReverseProcess> reverse;
  if (options.ddim) {
    reverse = std::make_unique<DdimReverse>(diffusion, 0.0);
  } else {
    reverse = std::make_unique<AncestralReverse>(diffusion);
  }
  GuidedDenoiser denoiser(model.denoiser, diffusion, options.guidance_scale);
  NoiseSource noise(options.seed, device);
  auto sampler = make_sampler(options.sampler, options.sampler_options);
  torch::Tensor canvas = sampler->sample(denoiser, *reverse, plan, noise);
  g.network_calls = denoiser.network_calls();

  static_cast<DecodedMotion&>(g) = decode_canvas(model, canvas);
  return g;
}

void write_generation(const std::string& out_dir, const GeneratedMotion& g, const GenerationOptions& o) {
  write_motion_files(out_dir, g);
  nlohmann::json j;
  j["fps"] = g.fps;
  j.update(settings_json(o));
  j["parents"] = g.skeleton.parents;
  j["joint_names"] = g.skeleton.names;
  j["segments"] = nlohmann::json::array();
  for (size_t i = 0; i < g.prompts.size(); ++i)
    j["segments"].push_back({{"text", g.prompts[i].text},
                             {"seconds", g.prompts[i].seconds},
                             {"first_frame", g.first_frames[i]},
                             {"n_frames", g.n_frames[i]},
                             {"windows", i < g.windows.size() ? g.windows[i] : 1}});
  for (size_t i = 0; i < g.prompts.size(); ++i)
    if (i < g.read_texts.size() && g.read_texts[i] != g.prompts[i].text) j["segments"][i]["read_as"] = g.read_texts[i];
  if (!g.notices.empty()) j["notices"] = g.notices;
  write_file_atomic(out_dir + "/segments.json", j.dump(2) + "\n");
}

}  // namespace pcmdm
