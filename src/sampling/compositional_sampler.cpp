#include "sampling/compositional_sampler.h"

#include "sampling/denoise_loop.h"
#include "sampling/sampler_registry.h"
#include "util/error.h"

namespace pcmdm {

struct CompositionalSampler::Run {
  std::vector<Window> windows;
  torch::Tensor texts, frame_mask;  // per window
  torch::Tensor x0_canvas;          // the previous step's blended x̂_0 (undefined before the first)
};

std::vector<Window> CompositionalSampler::make_windows(const std::vector<SegmentPlan>& segments,
                                                       int transition_frames) {
  const int half = transition_frames / 2, n = int(segments.size());
  std::vector<Window> windows;
  int start = 0;
  for (int i = 0; i < n; ++i) {
    const int before = i > 0 ? half : 0, after = i + 1 < n ? half : 0;  // Eq. 11
    windows.push_back({start - before, segments[i].n_frames + before + after});
    start += segments[i].n_frames;
  }
  return windows;
}

torch::Tensor CompositionalSampler::split_into_windows(const torch::Tensor& canvas,
                                                       const std::vector<Window>& windows) {
  std::vector<torch::Tensor> rows;
  for (const auto& w : windows) rows.push_back(canvas.narrow(0, w.first_frame, w.n_frames));
  return pad_batch(rows).first;
}

torch::Tensor CompositionalSampler::blend_windows(const torch::Tensor& x0_windows, const std::vector<Window>& windows,
                                                  int64_t canvas_frames) {
  auto sum = torch::zeros({canvas_frames, x0_windows.size(2)}, x0_windows.options());
  auto count = torch::zeros({canvas_frames, 1}, x0_windows.options());
  for (size_t i = 0; i < windows.size(); ++i) {
    const auto& w = windows[i];
    sum.narrow(0, w.first_frame, w.n_frames).add_(x0_windows[int64_t(i)].narrow(0, 0, w.n_frames));
    count.narrow(0, w.first_frame, w.n_frames).add_(1.0);
  }
  return sum / count;  // Eq. 15-16: w = 1 alone, 1/2 where two windows overlap
}

// Windows i > 0 are conditioned on the last h frames of window i-1's x̂_0.
static torch::Tensor past_of_windows(const torch::Tensor& x0_canvas, const std::vector<Window>& windows, int h) {
  std::vector<torch::Tensor> pasts;
  pasts.push_back(torch::zeros({1, h, x0_canvas.size(1)}, x0_canvas.options()));
  for (size_t i = 1; i < windows.size(); ++i) {
    const auto& prev = windows[i - 1];
    pasts.push_back(last_frames(x0_canvas.narrow(0, prev.first_frame, prev.n_frames), h));
  }
  return torch::cat(pasts, 0);
}

torch::Tensor CompositionalSampler::predict_windows(X0Predictor& model, const Run& run, const torch::Tensor& windows_t,
                                                    int64_t t) {
  DenoiserInput input{windows_t, run.texts, {}, {}, run.frame_mask};
  if (model.past_frames() > 0) {
    const int64_t n = int64_t(run.windows.size());
    input.past = past_of_windows(run.x0_canvas, run.windows, model.past_frames());
    input.has_past = torch::arange(n, torch::dtype(torch::kLong)).gt(0).to(windows_t.device());
  }
  return model.predict_x0(input, t);  // one batch: N windows x {cond, uncond}
}

// The authors' order: window i sees window i-1's prediction from this very step.
torch::Tensor CompositionalSampler::predict_windows_in_turn(X0Predictor& model, const Run& run,
                                                            const torch::Tensor& windows_t, int64_t t) {
  std::vector<torch::Tensor> x0_rows;
  torch::Tensor past;
  for (size_t i = 0; i < run.windows.size(); ++i) {
    const auto& w = run.windows[i];
    auto x_t = windows_t[int64_t(i)].narrow(0, 0, w.n_frames).unsqueeze(0);
    auto input = segment_input(model, x_t, run.texts[int64_t(i)], past);
    auto x0 = model.predict_x0(input, t)[0];
    if (model.past_frames() > 0) past = last_frames(x0, model.past_frames());
    x0_rows.push_back(x0);
  }
  return pad_batch(x0_rows).first;
}

// Alg. 1, one iteration: SPLIT, denoise each window with its prompt, blend, one posterior step.
torch::Tensor CompositionalSampler::step(X0Predictor& model, const ReverseProcess& reverse, Run& run,
                                         const torch::Tensor& canvas_t, int64_t t, NoiseSource& noise) const {
  auto windows_t = split_into_windows(canvas_t, run.windows);  // SPLIT(M_t), Eq. 12
  const bool in_turn = model.past_frames() > 0 && (options_.sequential_windows || !run.x0_canvas.defined());
  auto x0_windows =
      in_turn ? predict_windows_in_turn(model, run, windows_t, t) : predict_windows(model, run, windows_t, t);
  run.x0_canvas = blend_windows(x0_windows, run.windows, canvas_t.size(0));  // Eq. 14-16
  if (observer) observer(t, x0_windows, run.x0_canvas);
  // M_{t-1} ~ N(mu(M_t, x̂_0), beta~_t); the posterior mean is linear in x̂_0, so averaging x̂_0
  // on the overlaps is averaging mu (Eq. 14).
  return reverse.step(canvas_t.unsqueeze(0), run.x0_canvas.unsqueeze(0), t, noise)[0];
}

torch::Tensor CompositionalSampler::sample(X0Predictor& model, const ReverseProcess& reverse,
                                           const std::vector<SegmentPlan>& segments, NoiseSource& noise) {
  start_progress(reverse.num_steps());
  Run run;
  run.windows = make_windows(segments, options_.transition_frames);
  std::vector<torch::Tensor> texts;
  for (const auto& s : segments) texts.push_back(s.text_emb);
  run.texts = torch::stack(texts);
  std::vector<torch::Tensor> shapes;
  int64_t canvas_frames = 0;
  for (const auto& s : segments) canvas_frames += s.n_frames;
  for (const auto& w : run.windows) shapes.push_back(torch::zeros({w.n_frames, 1}));
  run.frame_mask = pad_batch(shapes).second.to(model.device());

  auto canvas = noise.randn({canvas_frames, model.feature_dim()});  // M_T ~ N(0, I)
  for (int64_t t = reverse.num_steps() - 1; t >= 0; --t) {
    canvas = step(model, reverse, run, canvas, t, noise);
    step_done();
  }
  return canvas;
}

static SamplerInfo compositional_sampler_info() {
  SamplerInfo i;
  i.name = "compositional";
  i.summary =
      "Compositional Transition Sampling (Eq. 10-16): all segments on one canvas, windows blended on L_Tr frames";
  i.streams = false;
  i.why_not_streams =
      "compositional sampling denoises the whole stream at once, so it cannot grow prompt by prompt: use POST "
      "/api/generate, or a session with \"revise_frames\" for a blended join";
  i.check_options = [](const SamplerOptions& o) {
    check_input(o.transition_frames >= 0 && o.transition_frames % 2 == 0, "--transition-frames",
                "must be an even number >= 0");
  };
  // Window i reaches L_Tr/2 frames into each neighbour (Eq. 11), so a segment must be longer
  // than L_Tr to keep frames of its own.
  i.window_frames = [](size_t index, const std::vector<int>& lengths, const SamplerOptions& o) {
    const int n = lengths[index], l_tr = o.transition_frames;
    check_input(lengths.size() == 1 || n > l_tr, "prompt " + std::to_string(index + 1),
                std::to_string(n) + " frames is not longer than the " + std::to_string(l_tr) + " transition frames");
    return n + l_tr;
  };
  return i;
}

SamplerEntry compositional_sampler_entry() { return entry_of<CompositionalSampler>(compositional_sampler_info()); }

}  // namespace pcmdm
