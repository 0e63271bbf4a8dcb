#include "sampling/compositional_sampler.h"

#include "sampling/independent_sampler.h"

namespace pcmdm {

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

torch::Tensor CompositionalSampler::blend_windows(const torch::Tensor& x0_windows,
                                                  const std::vector<Window>& windows,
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
static torch::Tensor past_of_windows(const torch::Tensor& x0_canvas, const std::vector<Window>& windows,
                                     int h) {
  std::vector<torch::Tensor> pasts;
  pasts.push_back(torch::zeros({1, h, x0_canvas.size(1)}, x0_canvas.options()));
  for (size_t i = 1; i < windows.size(); ++i) {
    const auto& prev = windows[i - 1];
    pasts.push_back(last_frames(x0_canvas.narrow(0, prev.first_frame, prev.n_frames), h));
  }
  return torch::cat(pasts, 0);
}

torch::Tensor CompositionalSampler::predict_windows(X0Predictor& model, const torch::Tensor& windows_t,
                                                    int64_t t) {
  DenoiserInput input{windows_t, texts_, {}, {}, frame_mask_};
  if (model.past_frames() > 0) {
    input.past = past_of_windows(x0_canvas_, windows_, model.past_frames());
    input.has_past = torch::arange(int64_t(windows_.size()), torch::dtype(torch::kLong)).gt(0).to(windows_t.device());
  }
  return model.predict_x0(input, t);  // one batch: N windows x {cond, uncond}
}

// The authors' order: window i sees window i-1's prediction from this very step.
torch::Tensor CompositionalSampler::predict_windows_in_turn(X0Predictor& model,
                                                            const torch::Tensor& windows_t, int64_t t) {
  std::vector<torch::Tensor> x0_rows;
  torch::Tensor past;
  for (size_t i = 0; i < windows_.size(); ++i) {
    const auto& w = windows_[i];
    auto x_t = windows_t[int64_t(i)].narrow(0, 0, w.n_frames).unsqueeze(0);
    auto input = segment_input(model, x_t, texts_[int64_t(i)], past);
    auto x0 = model.predict_x0(input, t)[0];
    if (model.past_frames() > 0) past = last_frames(x0, model.past_frames());
    x0_rows.push_back(x0);
  }
  return pad_batch(x0_rows).first;
}

// Alg. 1, one iteration: SPLIT, denoise each window with its prompt, blend, one posterior step.
torch::Tensor CompositionalSampler::step(X0Predictor& model, const ReverseProcess& reverse,
                                         const torch::Tensor& canvas_t, int64_t t, NoiseSource& noise) {
  auto windows_t = split_into_windows(canvas_t, windows_);  // SPLIT(M_t), Eq. 12
  const bool in_turn = model.past_frames() > 0 && (options_.sequential_windows || !x0_canvas_.defined());
  auto x0_windows = in_turn ? predict_windows_in_turn(model, windows_t, t) : predict_windows(model, windows_t, t);
  x0_canvas_ = blend_windows(x0_windows, windows_, canvas_t.size(0));  // Eq. 14-16
  if (observer) observer(t, x0_windows, x0_canvas_);
  // M_{t-1} ~ N(mu(M_t, x̂_0), beta~_t); the posterior mean is linear in x̂_0, so averaging x̂_0
  // on the overlaps is averaging mu (Eq. 14).
  return reverse.step(canvas_t.unsqueeze(0), x0_canvas_.unsqueeze(0), t, noise)[0];
}

torch::Tensor CompositionalSampler::sample(X0Predictor& model, const ReverseProcess& reverse,
                                           const std::vector<SegmentPlan>& segments, NoiseSource& noise) {
  start_progress(reverse.num_steps());
  windows_ = make_windows(segments, options_.transition_frames);
  std::vector<torch::Tensor> texts, masks;
  for (const auto& s : segments) texts.push_back(s.text_emb);
  texts_ = torch::stack(texts);
  std::vector<torch::Tensor> shapes;
  int64_t canvas_frames = 0;
  for (const auto& s : segments) canvas_frames += s.n_frames;
  for (const auto& w : windows_) shapes.push_back(torch::zeros({w.n_frames, 1}));
  frame_mask_ = pad_batch(shapes).second.to(model.device());
  x0_canvas_ = torch::Tensor();

  auto canvas = noise.randn({canvas_frames, model.feature_dim()});  // M_T ~ N(0, I)
  for (int64_t t = reverse.num_steps() - 1; t >= 0; --t) {
    canvas = step(model, reverse, canvas, t, noise);
    step_done();
  }
  return canvas;
}

}  // namespace pcmdm
