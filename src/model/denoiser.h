#pragma once
// The denoiser Y_theta(x_t, t, P, X^h) of PCMDM (paper Fig. 2): a transformer encoder over
//   [z_t = embed(t) + proj(text)] [h past tokens] [separator] [x_t frames ...]
// predicting the clean motion x0. MDM is the same network with past_frames = 0.
// Positions are fixed per slot (frames always start at position h + 2), and rows without a past
// mask the past and separator tokens, so a batch can mix rows with and without a past and give
// exactly what each row would give alone.
#include <torch/torch.h>

#include <nlohmann/json.hpp>

#include <string>

#include "model/correction_net.h"
#include "model/pre_ln_encoder.h"

namespace pcmdm {

struct DenoiserConfig {
  int feature_dim = 135;
  int latent_dim = 256;
  int num_heads = 4;
  int ff_dim = 1024;
  int num_layers = 8;
  double dropout = 0.1;
  int past_frames = 5;  // h; 0 makes plain MDM
  int text_dim = 512;
  int max_frames = 300;  // longest x_t the positional table covers
  // x0_hat = sqrt(abar_t) x_t + sqrt(1 - abar_t) F (v-prediction's parameterisation, EDM's
  // preconditioning with sigma_data = 1) instead of the paper's x0_hat = F: copying x_t at low
  // noise is then free, where a plain x0 network has to learn it (docs/QUALITY.md). Uses the
  // 1000-step cosine schedule every sampler here runs on. Off by default (the paper's Eq. 7).
  bool input_skip = false;
  // > 0: the Wiener blend instead, x0_hat = c (x_t / sqrt(abar_t)) + (1 - c) F with
  // c = sd^2 / (sigma_t^2 + sd^2), sigma_t^2 = (1 - abar_t) / abar_t, sd = skip_data_std: the
  // posterior mean of x_0 ~ N(F, sd^2) seen through the noise. F stays an x0 prediction where the
  // noise is high (c ~ 0; the paper's network, so its weights carry over), and x_t passes through
  // where the noise is below sd. sd is the spread of x_0 around what the conditions predict, in
  // normalised feature units (the shipped x0 network's error floor is 0.04-0.06 = sd^2). Not with
  // input_skip; 0 = off.
  double skip_data_std = 0.0;
  // > 0 (with skip_data_std): the blend's correction low-passed over frames, x0_hat = F +
  // G_w * (c (x_t / sqrt(abar_t) - F)), G_w a Gaussian of w = skip_smooth_frames sigma_t /
  // sqrt(sigma_t^2 + sd^2) frames (normalised over the real frames): x_t's slow part passes, its
  // frame-to-frame noise does not, and the more noise, the lower the cut (docs/MODEL.md). 0 = off.
  double skip_smooth_frames = 0.0;
  // > 0 (with skip_data_std): the blend's sd for the 3 root features instead (height and planar
  // velocity, motion/features.h), where the x0 network is surer than on the joints and x_t's noise
  // would be walked as drift. 0 = skip_data_std for every feature.
  double skip_root_data_std = 0.0;
  // The noise level on every frame token, not only on the condition token: W_in x_t (1 + s_t) + b_t,
  // [s_t, b_t] = W_film embed(t), W_film zero at initialisation (so a model trained without it
  // carries over unchanged). With t on the condition token alone, a frame token can only learn
  // how far to trust its own x_t through attention. Measured: about 10 % lower x0 MSE at equal
  // steps (not in metres), and not the use of x_t at low noise that the shipped network lacks
  // (docs/QUALITY.md, "Session 16"). Off by default (the paper's network).
  bool time_film = false;
  // A pre-LN stack instead of the paper's post-LN one (model/pre_ln_encoder.h): a residual stream
  // that no norm rescales carries W_in x_t to the output projection, so copying x_t at low noise is
  // one linear map. Tested with the copy probe (docs/QUALITY.md, "Session 22"). Another parameter
  // layout, so a run cannot switch it at a resume. Off by default (the paper's network).
  bool pre_ln = false;
  // > 0: a learned Wiener filter over frames corrects the network from what x_t still holds,
  // x0_hat = F + k_z * (x_t - sqrt(abar_t) F), with k_z [D, taps] = W_filter z_t one short FIR
  // filter per feature, chosen by the condition token z_t (noise level and text), W_filter zero at
  // initialisation (so a trained x0 network carries over unchanged). The session-14 smoothed blend
  // with its gains and widths learned per feature, noise level and text instead of set by formula:
  // the filter learns how much of x_t's residual is motion (slow) and how much noise (white), and
  // a linear map of z_t learns in few steps what the transformer is slow at (docs/QUALITY.md,
  // "Session 17"). Odd, at most 31; 0 = off. Not with the skips above.
  int learned_filter_taps = 0;
  // > 0 (with learned_filter_taps): the filter's output scaled by the Wiener blend's gain,
  // x0_hat = F + c_t k_z * (x_t / sqrt(abar_t) - F), c_t = sd^2 / (sigma_t^2 + sd^2) as for
  // skip_data_std: the filter is then off where the noise is far above sd (t >= 500 for sd = 0.22,
  // where the text and the pose are decided and the ungated filter passed noise), and k_z = identity
  // is the plain blend. 0 = ungated.
  double learned_filter_data_std = 0.0;
  // With learned_filter_taps: the taps also read the noise level's sinusoidal embedding sin(t)
  // through their own linear map, k_z = W_filter z_t + W_time sin(t), W_time zero at the start (so
  // it can be switched on when resuming). sin(t) is a fixed Fourier basis over t, so the taps'
  // profile over noise levels is a linear fit there, not bound to the time MLP the transformer
  // shapes. Off by default.
  bool learned_filter_time_basis = false;
  // > 0: a small convolutional net corrects the network from x_t's residual instead of a per-feature
  // filter (model/correction_net.h), x0_hat = F + sd sqrt(c_t) N(c_in (x_t - sqrt(abar_t) F), F, z_t)
  // with c_t the Wiener gain of correction_net_data_std = sd and c_in = 1 / sqrt(abar_t sd^2 +
  // 1 - abar_t), so that the net reads a residual of unit spread at every noise level and its
  // output is the size of the correction that level allows (EDM's preconditioning around F). Its
  // convolutions mix all features, so it can tell motion (a few coordinated directions) from noise
  // (independent in every feature), which a per-feature filter cannot. The width is its hidden
  // channels; zero output weights at the start. 0 = off. Not with the skips or the learned filter.
  int correction_net_width = 0;
  int correction_net_frames = 5;          // each convolution's kernel over frames (odd)
  double correction_net_data_std = 0.22;  // sd above: x_0's assumed spread around F
  // > 0: the correction only below this timestep (F alone at t >= it), so that above it the text
  // and the transformer decide what of x_t counts. No weights: may change when resuming. 0 = at
  // every noise level.
  int correction_net_max_t = 0;
  static constexpr int kSkipTimesteps = 1000;
  bool any_skip() const { return input_skip || skip_data_std > 0; }

  nlohmann::json to_json() const;
  // Throws BadInput on bad values and unknown keys (keys starting with '_' are comments);
  // missing keys keep their defaults. `where` names the input in messages (e.g. a file path).
  static DenoiserConfig from_json(const nlohmann::json& j, const std::string& where = "denoiser config");
  static DenoiserConfig from_file(const std::string& path);           // a JSON file, as from_json
  void validate(const std::string& where = "denoiser config") const;  // BadInput on nonsense
  int num_slots() const { return 1 + (past_frames > 0 ? past_frames + 1 : 0) + max_frames; }
};

class DenoiserImpl : public torch::nn::Module {
 public:
  explicit DenoiserImpl(const DenoiserConfig& config);

  // x_t [B, T, D]; timesteps [B] int64; text_emb [B, text_dim] (zeros = unconditional);
  // past [B, h, D] or undefined; has_past [B] bool or undefined (all true when past is given);
  // frame_mask [B, T] bool, true = real frame, or undefined (all real). Returns x0_hat [B, T, D]
  // (with input_skip, skip_data_std or learned_filter_taps, the network's output mixed with x_t as
  // in the config)
  // (values at padding frames are meaningless). With past_frames = 0 (MDM) past is ignored.
  // A row's output does not depend on padding frames, on its past when has_past is false, nor on
  // the other rows of the batch. Throws BadInput for shapes that do not fit the config (e.g. T
  // beyond max_frames).
  torch::Tensor forward(const torch::Tensor& x_t, const torch::Tensor& timesteps, const torch::Tensor& text_emb,
                        const torch::Tensor& past = {}, const torch::Tensor& has_past = {},
                        const torch::Tensor& frame_mask = {});

  const DenoiserConfig& config() const { return config_; }

  // Module::to, which also moves the skip's coefficient table (not a buffer), so that forward
  // only reads it and concurrent forwards on one model share it safely.
  using torch::nn::Module::to;
  void to(torch::Device device, torch::Dtype dtype, bool non_blocking = false) override;
  void to(torch::Device device, bool non_blocking = false) override;

 private:
  DenoiserConfig config_;
  // submodules are registered in the .cpp
  torch::nn::Linear input_proj_{nullptr}, output_proj_{nullptr}, text_proj_{nullptr};
  torch::nn::Linear past_proj_{nullptr};
  torch::nn::Linear time_film_{nullptr};            // only with config.time_film
  torch::nn::Linear learned_filter_{nullptr};       // only with config.learned_filter_taps
  torch::nn::Linear learned_filter_time_{nullptr};  // only with config.learned_filter_time_basis
  CorrectionNet correction_net_{nullptr};           // only with config.correction_net_width
  torch::nn::Sequential time_mlp_{nullptr};
  torch::Tensor separator_, positions_;
  // [kSkipTimesteps, 3, feature_dim]: per timestep and feature a, b, w with x0_hat = a x_t + b F, or F + G_w * (a x_t -
  // (1 - b) F) when smoothing. Not a buffer (the weights file is the same either way); kept on the device of the last
  // call so that a step reads its coefficients without a host sync.
  torch::Tensor skip_table_;
  torch::Tensor filter_table_;      // [kSkipTimesteps, 2]: sqrt(abar_t) and the filter's gain, kept like skip_table_
  torch::Tensor correction_table_;  // [kSkipTimesteps, 3]: sqrt(abar_t), c_in, sd sqrt(c_t), kept like skip_table_
  torch::nn::Dropout dropout_{nullptr};
  torch::nn::TransformerEncoder encoder_{nullptr};
  PreLnEncoder pre_ln_encoder_{nullptr};  // instead of encoder_ with config.pre_ln

  torch::Tensor per_timestep(const torch::Tensor& table, const torch::Tensor& timesteps,
                             const torch::Device& device) const;
  torch::Tensor filtered_correction(const torch::Tensor& residual, const torch::Tensor& condition,
                                    const torch::Tensor& timesteps);
  torch::Tensor time_embedding(const torch::Tensor& timesteps);
  void check_inputs(const torch::Tensor& x_t, const torch::Tensor& timesteps, const torch::Tensor& text_emb,
                    const torch::Tensor& past, const torch::Tensor& has_past, const torch::Tensor& frame_mask) const;
};
TORCH_MODULE(Denoiser);

}  // namespace pcmdm
