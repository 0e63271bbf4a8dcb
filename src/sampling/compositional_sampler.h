#pragma once
// Compositional Transition Sampling (paper Eq. 10-16, Algorithm 1). One noise canvas
// M = [X^1; ...; X^N]; window i is segment i extended by L_Tr/2 frames into each neighbour
// (Eq. 11), so adjacent windows overlap on L_Tr frames around each boundary (Eq. 10). At every step
// each window is denoised with its own prompt, the predictions are averaged where windows overlap
// (w = 1/2, Eq. 14-16) and one posterior step is taken on the whole canvas.
#include "sampling/sampler.h"

namespace pcmdm {

struct Window {
  int first_frame = 0;  // on the canvas
  int n_frames = 0;
};

class CompositionalSampler : public Sampler {
 public:
  using Sampler::Sampler;
  torch::Tensor sample(X0Predictor& model, const ReverseProcess& reverse, const Plan& plan,
                       NoiseSource& noise) override;

  // Eq. 11: the windows X'^i on a canvas of segments with these lengths.
  static std::vector<Window> make_windows(const std::vector<SegmentPlan>& segments, int transition_frames);
  // SPLIT(M_t), Eq. 12: the windows of the canvas [S, D] as a padded batch [N, max L', D].
  static torch::Tensor split_into_windows(const torch::Tensor& canvas, const std::vector<Window>& windows);
  // Eq. 14-16: per canvas frame, the mean of the predictions of the windows covering it
  // (w(i) = 1 outside overlaps, 1/2 inside).
  static torch::Tensor blend_windows(const torch::Tensor& x0_windows, const std::vector<Window>& windows,
                                     int64_t canvas_frames);

  // Called after each step with the windows' x̂_0 and the blended canvas x̂_0 (tests, diagnostics).
  std::function<void(int64_t t, const torch::Tensor& x0_windows, const torch::Tensor& x0_canvas)> observer;

 private:
  struct Run;  // one sample() call's state: sample() is reentrant
  torch::Tensor step(X0Predictor& model, const ReverseProcess& reverse, Run& run, const torch::Tensor& canvas_t,
                     int64_t t, NoiseSource& noise) const;
  static torch::Tensor predict_windows(X0Predictor& model, const Run& run, const torch::Tensor& windows_t, int64_t t);
  static torch::Tensor predict_windows_in_turn(X0Predictor& model, const Run& run, const torch::Tensor& windows_t,
                                               int64_t t);
};

}  // namespace pcmdm
