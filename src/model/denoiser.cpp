// The PCMDM / MDM denoiser (paper Sec. 4.3, Fig. 2): a post-LN (or with pre_ln pre-LN) transformer encoder over
//   slot 0: z_t = MLP(sin(t)) + W_text c         (MDM's TimestepEmbedder + text projection)
//   slots 1..h: W_past X^h_i, slot h+1: separator (the Past Encoder; absent when h = 0)
//   slots h+2..: W_in x_t^j                      (frames, always from slot h+2)
//                (with time_film: W_in x_t^j (1 + s_t) + b_t, [s_t, b_t] = W_film embed(t))
// with a sinusoidal position added per slot, returning x0_hat = W_out(encoder(...)) per frame,
// or with input_skip x0_hat = sqrt(abar_t) x_t + sqrt(1 - abar_t) W_out(encoder(...)), or the
// Wiener blend x0_hat = F + G_w * (c (x_t / sqrt(abar_t) - F)) (G_w = 1 unless skip_smooth_frames),
// or with learned_filter_taps x0_hat = F + g_t k_z * (x_t - sqrt(abar_t) F), k_z = W_filter z_t,
// g_t = 1, or c_t / sqrt(abar_t) with learned_filter_data_std (+ W_time sin(t) in k_z with
// learned_filter_time_basis), or with correction_net_width
// x0_hat = F + sd sqrt(c_t) N(c_in (x_t - sqrt(abar_t) F), F, z_t) (model/correction_net.h).
#include <cmath>

#include "diffusion/gaussian_diffusion.h"
#include "model/denoiser.h"
#include "util/error.h"

namespace pcmdm {

namespace {

// MDM's PositionalEncoding table for arbitrary positions p [N]: pe[2i] = sin(p w_i),
// pe[2i+1] = cos(p w_i), w_i = 10000^(-2i/d), in float32 as the authors compute it.
torch::Tensor sinusoidal(const torch::Tensor& positions, int64_t dim) {
  const torch::Tensor w =
      torch::exp(torch::arange(0, dim, 2, positions.options()) * (-std::log(10000.0) / double(dim)));
  const torch::Tensor angles = positions.unsqueeze(1) * w.unsqueeze(0);              // [N, d/2]
  return torch::stack({torch::sin(angles), torch::cos(angles)}, 2).view({-1, dim});  // interleaved
}

std::string shape_of(const torch::Tensor& t) {
  std::string s = "[";
  for (int64_t i = 0; i < t.dim(); ++i) s += (i ? ", " : "") + std::to_string(t.size(i));
  return s + "]";
}

// G_w * r over frames with each row's own width per feature, w [B, D] (0 = r itself), normalised
// by the kernel's mass on real frames, so that the ends of a clip and its padding do not pull
// toward zero.
torch::Tensor smooth_over_frames(const torch::Tensor& r, const torch::Tensor& width, const torch::Tensor& real,
                                 int64_t radius) {
  const int64_t batch = r.size(0), frames = r.size(1), dim = r.size(2);
  const torch::Tensor offsets = torch::arange(-radius, radius + 1, r.options());
  const torch::Tensor kernel =  // [B * D, 1, K]
      torch::exp(-0.5 * (offsets.view({1, 1, -1}) / width.clamp_min(1e-3).unsqueeze(-1)).square())
          .view({batch * dim, 1, -1});
  const torch::Tensor m = real.to(r.scalar_type());  // [B, T]
  const torch::Tensor rows = (r * m.unsqueeze(-1)).transpose(1, 2).reshape({1, batch * dim, frames});
  const torch::Tensor masks = m.unsqueeze(1).expand({batch, dim, frames}).reshape({1, batch * dim, frames});
  const torch::Tensor sum = torch::conv1d(rows, kernel, {}, 1, radius, 1, batch * dim);
  const torch::Tensor mass = torch::conv1d(masks, kernel, {}, 1, radius, 1, batch * dim);
  return (sum / mass.clamp_min(1e-6)).view({batch, dim, frames}).transpose(1, 2);
}

// c = sd^2 / (sigma^2 + sd^2): the posterior weight of y = x_0 + sigma eps against a prior of spread
// sd (the Wiener blend's, and the learned filter's gate).
double wiener_gain(double sigma2, double sd) { return sd * sd / (sigma2 + sd * sd); }

}  // namespace

DenoiserImpl::DenoiserImpl(const DenoiserConfig& config) : config_(config) {
  config_.validate();
  namespace nn = torch::nn;
  const int64_t d = config_.latent_dim;
  time_mlp_ = register_module("time_mlp", nn::Sequential(nn::Linear(d, d), nn::SiLU(), nn::Linear(d, d)));
  text_proj_ = register_module("text_proj", nn::Linear(config_.text_dim, d));
  if (config_.past_frames > 0) {
    past_proj_ = register_module("past_proj", nn::Linear(config_.feature_dim, d));
    separator_ = register_parameter("separator", torch::randn({d}));
  }
  input_proj_ = register_module("input_proj", nn::Linear(config_.feature_dim, d));
  if (config_.time_film) {
    time_film_ = register_module("time_film", nn::Linear(d, 2 * d));
    torch::NoGradGuard no_grad;  // zero: the network starts as the one without it
    time_film_->weight.zero_();
    time_film_->bias.zero_();
  }
  if (config_.learned_filter_taps > 0) {
    learned_filter_ =
        register_module("learned_filter", nn::Linear(d, int64_t(config_.feature_dim) * config_.learned_filter_taps));
    torch::NoGradGuard no_grad;  // zero: the network starts as the x0 network without it
    learned_filter_->weight.zero_();
    learned_filter_->bias.zero_();
  }
  if (config_.learned_filter_time_basis) {
    learned_filter_time_ = register_module(
        "learned_filter_time",
        nn::Linear(nn::LinearOptions(d, int64_t(config_.feature_dim) * config_.learned_filter_taps).bias(false)));
    torch::NoGradGuard no_grad;
    learned_filter_time_->weight.zero_();
  }
  if (config_.correction_net_width > 0)
    correction_net_ = register_module("correction_net", CorrectionNet(config_.feature_dim, config_.correction_net_width,
                                                                      config_.correction_net_frames, d));
  positions_ = register_buffer("positions", sinusoidal(torch::arange(config_.num_slots(), torch::kFloat32), d));
  dropout_ = register_module("dropout", nn::Dropout(config_.dropout));
  if (config_.pre_ln) {
    pre_ln_encoder_ = register_module(
        "pre_ln_encoder", PreLnEncoder(d, config_.num_heads, config_.ff_dim, config_.dropout, config_.num_layers));
  } else {  // post-LN: MDM's and the authors' layer (LibTorch's C++ layer has no norm_first option)
    const nn::TransformerEncoderLayer layer(nn::TransformerEncoderLayerOptions(d, config_.num_heads)
                                                .dim_feedforward(config_.ff_dim)
                                                .dropout(config_.dropout)
                                                .activation(torch::kGELU));
    encoder_ =
        register_module("encoder", nn::TransformerEncoder(nn::TransformerEncoderOptions(layer, config_.num_layers)));
  }
  output_proj_ = register_module("output_proj", nn::Linear(d, config_.feature_dim));
  const Schedule schedule = config_.any_skip() || config_.learned_filter_taps > 0 || config_.correction_net_width > 0
                                ? make_schedule(cosine_betas(DenoiserConfig::kSkipTimesteps))
                                : Schedule{};
  if (config_.learned_filter_taps > 0) {
    std::vector<float> table;  // [timestep][sqrt(abar_t), gain]
    const double sd = config_.learned_filter_data_std;
    for (const double abar : schedule.alphas_cumprod) {
      const double sigma2 = (1.0 - abar) / abar;
      table.push_back(float(std::sqrt(abar)));
      table.push_back(sd > 0 ? float(wiener_gain(sigma2, sd) / std::sqrt(abar)) : 1.0f);
    }
    filter_table_ = torch::tensor(table).view({DenoiserConfig::kSkipTimesteps, 2});
  }
  if (config_.correction_net_width > 0) {
    std::vector<float> table;  // [timestep][sqrt(abar_t), c_in, c_out]
    const double sd = config_.correction_net_data_std;
    const int max_t = config_.correction_net_max_t > 0 ? config_.correction_net_max_t : DenoiserConfig::kSkipTimesteps;
    for (int t = 0; t < DenoiserConfig::kSkipTimesteps; ++t) {
      const double abar = schedule.alphas_cumprod[size_t(t)];
      table.push_back(float(std::sqrt(abar)));
      table.push_back(float(1.0 / std::sqrt(abar * sd * sd + 1.0 - abar)));
      table.push_back(t < max_t ? float(sd * std::sqrt(wiener_gain((1.0 - abar) / abar, sd))) : 0.0f);
    }
    correction_table_ = torch::tensor(table).view({DenoiserConfig::kSkipTimesteps, 3});
  }
  if (config_.any_skip()) {
    std::vector<float> table;  // [timestep][a, b, w][feature]
    for (const double abar : schedule.alphas_cumprod) {
      const double sigma2 = (1.0 - abar) / abar;
      std::vector<float> a, b, w;
      for (int d = 0; d < config_.feature_dim; ++d) {
        if (config_.input_skip) {
          a.push_back(float(std::sqrt(abar))), b.push_back(float(std::sqrt(1.0 - abar))), w.push_back(0.0f);
          continue;
        }
        // The Wiener blend: c on x_t / sqrt(abar_t), 1 - c on F, with the feature's own sd.
        const double sd = d < 3 && config_.skip_root_data_std > 0 ? config_.skip_root_data_std : config_.skip_data_std;
        const double c = wiener_gain(sigma2, sd);
        a.push_back(float(c / std::sqrt(abar))), b.push_back(float(1.0 - c));
        w.push_back(float(config_.skip_smooth_frames * std::sqrt(sigma2 / (sigma2 + sd * sd))));
      }
      for (const auto* row : {&a, &b, &w}) table.insert(table.end(), row->begin(), row->end());
    }
    skip_table_ = torch::tensor(table).view({DenoiserConfig::kSkipTimesteps, 3, config_.feature_dim});
  }
}

// Each row's entry of a per-timestep table (the skip's (a, b, w) per feature [B, 3, D], the
// learned filter's sqrt(abar_t) and gain [B, 2], or the correction net's [B, 3]).
// Timesteps are checked where they already are on the host; on an accelerator they are clamped
// instead, as reading them back would stall every step.
torch::Tensor DenoiserImpl::per_timestep(const torch::Tensor& table, const torch::Tensor& timesteps,
                                         const torch::Device& device) const {
  torch::Tensor t = timesteps.to(torch::kInt64);
  if (t.device().is_cpu()) {
    const int64_t lo = t.min().item<int64_t>(), hi = t.max().item<int64_t>();
    for (const int64_t v : {lo, hi})
      check_input(v >= 0 && v < DenoiserConfig::kSkipTimesteps, "denoiser",
                  "timestep " + std::to_string(v) + " is outside the input skip's 0.." +
                      std::to_string(DenoiserConfig::kSkipTimesteps - 1));
  }
  return table.to(device).index_select(0, t.to(device).clamp(0, DenoiserConfig::kSkipTimesteps - 1));
}

// k_z * r: each row's own FIR filter per feature over frames, taps [B, D, K] = W_filter z_t,
// centred, zero beyond the clip (the residual is zero at padding frames). The taps differ per row
// and feature, so as a convolution this would be B x D groups of one channel; a product with the
// frames' windows is plainer.
torch::Tensor DenoiserImpl::filtered_correction(const torch::Tensor& residual, const torch::Tensor& condition,
                                                const torch::Tensor& timesteps) {
  const int64_t batch = residual.size(0), dim = residual.size(2), taps = config_.learned_filter_taps;
  torch::Tensor kernel = learned_filter_->forward(condition);
  if (config_.learned_filter_time_basis)
    kernel = kernel + learned_filter_time_->forward(sinusoidal(timesteps.to(positions_.options()), config_.latent_dim));
  kernel = kernel.view({batch, dim, taps});
  const torch::Tensor windows =  // [B, T, D, K]: frame j's window j - K/2 .. j + K/2
      torch::constant_pad_nd(residual, {0, 0, taps / 2, taps / 2}).unfold(1, taps, 1);
  return (windows * kernel.unsqueeze(1)).sum(-1);
}

void DenoiserImpl::to(torch::Device device, torch::Dtype dtype, bool non_blocking) {
  torch::nn::Module::to(device, dtype, non_blocking);
  if (skip_table_.defined()) skip_table_ = skip_table_.to(device);
  if (filter_table_.defined()) filter_table_ = filter_table_.to(device);
  if (correction_table_.defined()) correction_table_ = correction_table_.to(device);
}

void DenoiserImpl::to(torch::Device device, bool non_blocking) {
  torch::nn::Module::to(device, non_blocking);
  if (skip_table_.defined()) skip_table_ = skip_table_.to(device);
  if (filter_table_.defined()) filter_table_ = filter_table_.to(device);
  if (correction_table_.defined()) correction_table_ = correction_table_.to(device);
}

// embed(t): MDM's TimestepEmbedder (sinusoid -> Linear, SiLU, Linear).
torch::Tensor DenoiserImpl::time_embedding(const torch::Tensor& timesteps) {
  return time_mlp_->forward(sinusoidal(timesteps.to(positions_.options()), config_.latent_dim));
}

torch::Tensor DenoiserImpl::forward(const torch::Tensor& x_t, const torch::Tensor& timesteps,
                                    const torch::Tensor& text_emb, const torch::Tensor& past,
                                    const torch::Tensor& has_past, const torch::Tensor& frame_mask) {
  check_inputs(x_t, timesteps, text_emb, past, has_past, frame_mask);
  const int64_t batch = x_t.size(0), frames = x_t.size(1), h = config_.past_frames;
  const auto bool_opts = torch::TensorOptions().dtype(torch::kBool).device(x_t.device());
  const torch::Tensor real =
      frame_mask.defined() ? frame_mask.to(torch::kBool) : torch::ones({batch, frames}, bool_opts);
  // Padding frames are zeroed so that nothing there (not even NaN) reaches a real token.
  const torch::Tensor x = x_t.masked_fill(real.logical_not().unsqueeze(-1), 0.0);
  const int64_t first_frame_slot = h > 0 ? h + 2 : 1;

  const torch::Tensor time = time_embedding(timesteps);                  // [B, d]
  const torch::Tensor condition = time + text_proj_->forward(text_emb);  // z_t
  std::vector<torch::Tensor> tokens = {condition.unsqueeze(1)};
  std::vector<torch::Tensor> ignore = {torch::zeros({batch, 1}, bool_opts)};
  std::vector<torch::Tensor> slots = {positions_.slice(0, 0, 1)};
  if (h > 0 && past.defined()) {  // rows without a past keep the slots, masked out
    const torch::Tensor with_past = has_past.defined() ? has_past.to(torch::kBool) : torch::ones({batch}, bool_opts);
    const torch::Tensor past_clean = past.masked_fill(with_past.logical_not().view({batch, 1, 1}), 0.0);
    tokens.push_back(past_proj_->forward(past_clean));  // Past Encoder
    tokens.push_back(separator_.view({1, 1, -1}).expand({batch, 1, -1}));
    ignore.push_back(with_past.logical_not().view({batch, 1}).expand({batch, h + 1}));
    slots.push_back(positions_.slice(0, 1, h + 2));
  }
  torch::Tensor frames_in = input_proj_->forward(x);
  if (config_.time_film) {
    const auto film = time_film_->forward(time).unsqueeze(1).chunk(2, -1);  // s_t, b_t [B, 1, d]
    frames_in = frames_in * (1.0 + film[0]) + film[1];
  }
  tokens.push_back(frames_in);
  ignore.push_back(real.logical_not());
  slots.push_back(positions_.slice(0, first_frame_slot, first_frame_slot + frames));

  const torch::Tensor seq = dropout_->forward(torch::cat(tokens, 1) + torch::cat(slots, 0).unsqueeze(0));
  const torch::Tensor out = config_.pre_ln
                                ? pre_ln_encoder_->forward(seq.transpose(0, 1), torch::cat(ignore, 1))
                                : encoder_->forward(seq.transpose(0, 1), {}, torch::cat(ignore, 1));  // [S, B, d]
  const torch::Tensor f = output_proj_->forward(out.slice(0, out.size(0) - frames).transpose(0, 1));
  if (config_.learned_filter_taps > 0) {
    const torch::Tensor k =
        per_timestep(filter_table_, timesteps, f.device()).to(f.scalar_type()).view({batch, 2, 1, 1});
    const torch::Tensor residual = (x - k.select(1, 0) * f).masked_fill(real.logical_not().unsqueeze(-1), 0.0);
    return f + k.select(1, 1) * filtered_correction(residual, condition, timesteps);
  }
  if (config_.correction_net_width > 0) {  // F + sd sqrt(c_t) N(c_in r, F, z_t)
    const torch::Tensor k =
        per_timestep(correction_table_, timesteps, f.device()).to(f.scalar_type()).view({batch, 3, 1, 1});
    const torch::Tensor residual = (x - k.select(1, 0) * f).masked_fill(real.logical_not().unsqueeze(-1), 0.0);
    return f + k.select(1, 2) * correction_net_->forward(k.select(1, 1) * residual, f, condition, real);
  }
  if (!config_.any_skip()) return f;
  const torch::Tensor k = per_timestep(skip_table_, timesteps, f.device()).to(f.scalar_type());  // [B, 3, D]
  const torch::Tensor a = k.select(1, 0).unsqueeze(1), b = k.select(1, 1).unsqueeze(1);
  if (config_.skip_smooth_frames == 0.0) return a * x + b * f;
  const int64_t radius = int64_t(std::ceil(3.0 * config_.skip_smooth_frames));
  return f + smooth_over_frames(a * x - (1.0 - b) * f, k.select(1, 2), real, radius);
}

void DenoiserImpl::check_inputs(const torch::Tensor& x_t, const torch::Tensor& timesteps, const torch::Tensor& text_emb,
                                const torch::Tensor& past, const torch::Tensor& has_past,
                                const torch::Tensor& frame_mask) const {
  const std::string where = "denoiser";
  check_input(x_t.defined() && x_t.dim() == 3 && x_t.size(2) == config_.feature_dim, where,
              "x_t must be [B, T, " + std::to_string(config_.feature_dim) + "], got " + shape_of(x_t));
  const int64_t batch = x_t.size(0), frames = x_t.size(1);
  check_input(frames >= 1 && frames <= config_.max_frames, where,
              std::to_string(frames) + " frames is outside what the model covers (1.." +
                  std::to_string(config_.max_frames) + ")");
  check_input(timesteps.defined() && timesteps.dim() == 1 && timesteps.size(0) == batch, where,
              "timesteps must be [" + std::to_string(batch) + "], got " + shape_of(timesteps));
  check_input(
      text_emb.defined() && text_emb.dim() == 2 && text_emb.size(0) == batch && text_emb.size(1) == config_.text_dim,
      where, "text_emb must be [B, " + std::to_string(config_.text_dim) + "], got " + shape_of(text_emb));
  if (config_.past_frames > 0 && past.defined())
    check_input(past.dim() == 3 && past.size(0) == batch && past.size(1) == config_.past_frames &&
                    past.size(2) == config_.feature_dim,
                where,
                "past must be [B, " + std::to_string(config_.past_frames) + ", " + std::to_string(config_.feature_dim) +
                    "], got " + shape_of(past));
  if (has_past.defined())
    check_input(has_past.dim() == 1 && has_past.size(0) == batch, where,
                "has_past must be [B], got " + shape_of(has_past));
  if (frame_mask.defined())
    check_input(frame_mask.dim() == 2 && frame_mask.size(0) == batch && frame_mask.size(1) == frames, where,
                "frame_mask must be [B, T], got " + shape_of(frame_mask));
}

}  // namespace pcmdm
