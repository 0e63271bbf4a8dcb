// The denoiser's contract: shapes, masking (padding, rows without a past), batching, conditioning,
// parameters, determinism, and that it can learn.
#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <limits>

#include "diffusion/gaussian_diffusion.h"
#include "model/denoiser.h"
#include "util/error.h"

namespace pcmdm {
namespace {

torch::Device test_device() {
  const char* d = std::getenv("PCMDM_TEST_DEVICE");
  if (d && std::string(d) == "cuda" && torch::cuda::is_available()) return torch::kCUDA;
  return torch::kCPU;
}

constexpr int kD = 12, kText = 16, kPast = 3;

DenoiserConfig small_config(int past_frames = kPast) {
  DenoiserConfig c;
  c.feature_dim = kD;
  c.latent_dim = 32;
  c.num_heads = 4;
  c.ff_dim = 64;
  c.num_layers = 2;
  c.dropout = 0.1;
  c.past_frames = past_frames;
  c.text_dim = kText;
  c.max_frames = 40;
  return c;
}

Denoiser make_eval_model(int past_frames = kPast, uint64_t seed = 1) {
  torch::manual_seed(seed);
  Denoiser m(small_config(past_frames));
  m->to(test_device());
  m->eval();
  return m;
}

torch::Tensor randn(std::vector<int64_t> shape) { return torch::randn(shape).to(test_device()); }
torch::Tensor steps(std::vector<int64_t> t) { return torch::tensor(t, torch::kInt64).to(test_device()); }
torch::Tensor bools(std::vector<int64_t> v) { return torch::tensor(v).to(torch::kBool).to(test_device()); }
double max_abs(const torch::Tensor& a) { return a.abs().max().item<double>(); }

// Different shapes take different BLAS blockings, so "the same" means equal to float rounding.
constexpr double kSame = 1e-5;

TEST(Denoiser, OutputHasTheShapeOfXt) {
  torch::NoGradGuard no_grad;
  Denoiser m = make_eval_model();
  const torch::Tensor out =
      m->forward(randn({3, 17, kD}), steps({0, 500, 999}), randn({3, kText}), randn({3, kPast, kD}));
  EXPECT_EQ(out.sizes(), (std::vector<int64_t>{3, 17, kD}));
  EXPECT_TRUE(torch::isfinite(out).all().item<bool>());
}

TEST(Denoiser, PaddingFramesDoNotChangeRealFrames) {
  torch::NoGradGuard no_grad;
  Denoiser m = make_eval_model();
  const torch::Tensor x = randn({1, 10, kD}), t = steps({321}), c = randn({1, kText});
  const torch::Tensor past = randn({1, kPast, kD});
  const torch::Tensor alone = m->forward(x, t, c, past);
  const torch::Tensor mask =
      torch::cat({torch::ones({1, 10}), torch::zeros({1, 6})}, 1).to(torch::kBool).to(test_device());
  const torch::Tensor padded = torch::cat({x, randn({1, 6, kD})}, 1);
  const torch::Tensor garbage =
      torch::cat({x, torch::full({1, 6, kD}, std::numeric_limits<float>::quiet_NaN()).to(test_device())}, 1);
  const torch::Tensor out1 = m->forward(padded, t, c, past, {}, mask).slice(1, 0, 10);
  const torch::Tensor out2 = m->forward(garbage, t, c, past, {}, mask).slice(1, 0, 10);
  EXPECT_LT(max_abs(out1 - alone), kSame);
  EXPECT_LT(max_abs(out2 - alone), kSame);
}

TEST(Denoiser, BatchMixingRowsWithAndWithoutPastGivesEachRowItsOwnOutput) {
  torch::NoGradGuard no_grad;
  Denoiser m = make_eval_model();
  const torch::Tensor x = randn({3, 14, kD}), t = steps({10, 500, 999}), c = randn({3, kText});
  torch::Tensor past = randn({3, kPast, kD});
  past[1].fill_(std::numeric_limits<float>::quiet_NaN());  // row 1 has no past: its past is unused
  const torch::Tensor has_past = bools({1, 0, 1});
  const torch::Tensor mask = torch::ones({3, 14}).to(torch::kBool).to(test_device());
  mask[0].slice(0, 9).fill_(false);  // row 0 has 9 real frames
  const torch::Tensor batch = m->forward(x, t, c, past, has_past, mask);

  const torch::Tensor row0 =
      m->forward(x.slice(0, 0, 1).slice(1, 0, 9), t.slice(0, 0, 1), c.slice(0, 0, 1), past.slice(0, 0, 1));
  const torch::Tensor row1 = m->forward(x.slice(0, 1, 2), t.slice(0, 1, 2), c.slice(0, 1, 2));
  const torch::Tensor row2 = m->forward(x.slice(0, 2, 3), t.slice(0, 2, 3), c.slice(0, 2, 3), past.slice(0, 2, 3));
  EXPECT_LT(max_abs(batch.slice(0, 0, 1).slice(1, 0, 9) - row0), kSame);
  EXPECT_LT(max_abs(batch.slice(0, 1, 2) - row1), kSame);
  EXPECT_LT(max_abs(batch.slice(0, 2, 3) - row2), kSame);
}

TEST(Denoiser, ThePastChangesTheOutputOnlyForRowsThatHaveOne) {
  torch::NoGradGuard no_grad;
  Denoiser m = make_eval_model();
  const torch::Tensor x = randn({2, 8, kD}), t = steps({200, 200}), c = randn({2, kText});
  const torch::Tensor has_past = bools({1, 0});
  const torch::Tensor a = m->forward(x, t, c, randn({2, kPast, kD}), has_past);
  const torch::Tensor b = m->forward(x, t, c, randn({2, kPast, kD}), has_past);
  EXPECT_GT(max_abs(a[0] - b[0]), 1e-3);
  EXPECT_EQ(max_abs(a[1] - b[1]), 0.0);
  // a past versus none at all
  const torch::Tensor none = m->forward(x, t, c);
  EXPECT_GT(max_abs(a[0] - none[0]), 1e-3);
}

TEST(Denoiser, TextAndTimestepChangeTheOutput) {
  torch::NoGradGuard no_grad;
  Denoiser m = make_eval_model();
  const torch::Tensor x = randn({1, 8, kD}), c = randn({1, kText});
  const torch::Tensor base = m->forward(x, steps({100}), c);
  EXPECT_GT(max_abs(m->forward(x, steps({100}), randn({1, kText})) - base), 1e-3);
  EXPECT_GT(max_abs(m->forward(x, steps({100}), torch::zeros_like(c)) - base), 1e-3);  // unconditional
  EXPECT_GT(max_abs(m->forward(x, steps({900}), c) - base), 1e-3);
}

// Parameters counted by hand: Linear(a, b) has a b + b, a post-LN encoder layer has attention
// (4 d^2 + 4 d), feed-forward (2 d ff + ff + d) and two LayerNorms (4 d).
int64_t expected_parameters(const DenoiserConfig& c) {
  const int64_t d = c.latent_dim, D = c.feature_dim, ff = c.ff_dim;
  const int64_t layer = 4 * d * d + 4 * d + 2 * d * ff + ff + d + 4 * d;
  int64_t n = 2 * (d * d + d) + (c.text_dim * d + d) + (D * d + d) + (d * D + D) + c.num_layers * layer;
  if (c.past_frames > 0) n += (D * d + d) + d;  // past projection and separator
  return n;
}

int64_t count_parameters(torch::nn::Module& m) {
  int64_t n = 0;
  for (const auto& p : m.parameters()) n += p.numel();
  return n;
}

TEST(Denoiser, MdmHasNoPastParametersAndIgnoresAPast) {
  torch::NoGradGuard no_grad;
  Denoiser mdm = make_eval_model(0);
  for (const auto& item : mdm->named_parameters()) {
    EXPECT_EQ(item.key().find("past"), std::string::npos) << item.key();
    EXPECT_EQ(item.key().find("separator"), std::string::npos) << item.key();
  }
  EXPECT_EQ(count_parameters(*mdm), expected_parameters(small_config(0)));
  Denoiser pcmdm = make_eval_model(kPast);
  EXPECT_EQ(count_parameters(*pcmdm), expected_parameters(small_config(kPast)));
  const torch::Tensor x = randn({1, 6, kD}), t = steps({5}), c = randn({1, kText});
  EXPECT_TRUE(torch::equal(mdm->forward(x, t, c), mdm->forward(x, t, c, randn({1, 5, kD}))));
}

TEST(Denoiser, SameSeedGivesTheSameNetworkAndOutput) {
  torch::NoGradGuard no_grad;
  torch::manual_seed(3);
  const torch::Tensor x = randn({2, 7, kD}), c = randn({2, kText}), past = randn({2, kPast, kD});
  const torch::Tensor a = make_eval_model(kPast, 11)->forward(x, steps({1, 2}), c, past);
  const torch::Tensor b = make_eval_model(kPast, 11)->forward(x, steps({1, 2}), c, past);
  const torch::Tensor other = make_eval_model(kPast, 12)->forward(x, steps({1, 2}), c, past);
  EXPECT_TRUE(torch::equal(a, b));
  EXPECT_GT(max_abs(a - other), 1e-3);
}

TEST(Denoiser, RejectsInputsThatDoNotFitTheConfig) {
  torch::NoGradGuard no_grad;
  Denoiser m = make_eval_model();
  const auto expect_bad = [](const std::function<void()>& f, const std::string& what) {
    try {
      f();
      ADD_FAILURE() << "accepted " << what;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput) << what;
    }
  };
  const torch::Tensor t = steps({1}), c = randn({1, kText});
  expect_bad([&] { m->forward(randn({1, 41, kD}), t, c); }, "41 frames (max 40)");
  expect_bad([&] { m->forward(randn({1, 8, kD + 1}), t, c); }, "wrong feature size");
  expect_bad([&] { m->forward(randn({1, 8, kD}), t, randn({1, kText + 1})); }, "wrong text size");
  expect_bad([&] { m->forward(randn({1, 8, kD}), t, c, randn({1, kPast + 1, kD})); }, "wrong past");
  expect_bad([&] { m->forward(randn({1, 8, kD}), steps({1, 2}), c); }, "wrong timesteps");
  expect_bad(
      [] {
        Denoiser(DenoiserConfig::from_json({{"latent_dim", 30}, {"num_heads", 4}}));
      },
      "heads not dividing latent");
}

TEST(Denoiser, TinyModelOverfitsOneMapping) {
  torch::manual_seed(5);
  DenoiserConfig cfg = small_config();
  cfg.latent_dim = 64;
  cfg.ff_dim = 128;
  cfg.dropout = 0.0;
  Denoiser m(cfg);
  m->to(test_device());
  const torch::Tensor x_t = randn({4, 16, kD}), x0 = randn({4, 16, kD});
  const torch::Tensor t = steps({50, 300, 600, 900}), c = randn({4, kText}), past = randn({4, kPast, kD});
  const torch::Tensor has_past = bools({1, 1, 0, 1});
  torch::optim::Adam opt(m->parameters(), torch::optim::AdamOptions(2e-3));
  double first = 0.0, last = 0.0;
  for (int step = 0; step < 200; ++step) {
    const torch::Tensor loss = torch::mse_loss(m->forward(x_t, t, c, past, has_past), x0);
    if (step == 0) first = loss.item<double>();
    last = loss.item<double>();
    opt.zero_grad();
    loss.backward();
    opt.step();
  }
  EXPECT_LT(last, first / 10.0) << "loss " << first << " -> " << last;
}

// A network built from `c` holding `plain`'s weights, in eval mode: the skips change what the same
// weights compute, not the weights.
Denoiser with_weights_of(Denoiser& plain, const DenoiserConfig& c) {
  Denoiser out(c);
  out->to(test_device());
  out->eval();
  auto from = plain->named_parameters(true), to = out->named_parameters(true);
  for (const auto& p : from) to[p.key()].copy_(p.value());
  return out;
}

// input_skip: x0_hat = sqrt(abar_t) x_t + sqrt(1 - abar_t) F with F the same weights' plain output.
TEST(Denoiser, InputSkipMixesXtIntoTheSameWeightsOutput) {
  torch::NoGradGuard no_grad;
  Denoiser plain = make_eval_model();
  DenoiserConfig c = small_config();
  c.input_skip = true;
  Denoiser skip = with_weights_of(plain, c);
  const torch::Tensor x_t = randn({3, 9, kD}), text = randn({3, kText}), past = randn({3, kPast, kD});
  const torch::Tensor t = steps({0, 500, 999});
  const torch::Tensor f = plain->forward(x_t, t, text, past), out = skip->forward(x_t, t, text, past);
  const Schedule s = make_schedule(cosine_betas(1000));
  for (int64_t row = 0; row < 3; ++row) {
    const double abar = s.alphas_cumprod[size_t(t[row].item<int64_t>())];
    const torch::Tensor expected = std::sqrt(abar) * x_t[row] + std::sqrt(1.0 - abar) * f[row];
    EXPECT_LT(max_abs(out[row] - expected), kSame) << "row " << row;
  }
  // At t = 0 the output is nearly the input itself: copying costs the network nothing.
  EXPECT_LT(max_abs(out[0] - x_t[0]), 0.05 * (1.0 + max_abs(f[0])));
  EXPECT_THROW(skip->forward(x_t, steps({0, 500, 1000}), text, past), Error);
  // The weights file is the same either way: no buffer was added.
  EXPECT_EQ(plain->named_buffers(true).size(), skip->named_buffers(true).size());
}

TEST(Denoiser, InputSkipIsOffByDefaultAndWrittenOnlyWhenOn) {
  DenoiserConfig c = small_config();
  EXPECT_FALSE(c.input_skip);
  EXPECT_FALSE(c.to_json().contains("input_skip"));
  c.input_skip = true;
  EXPECT_EQ(c.to_json()["input_skip"], true);
  EXPECT_TRUE(DenoiserConfig::from_json(c.to_json()).input_skip);
  nlohmann::json bad = c.to_json();
  bad["input_skip"] = 1;
  EXPECT_THROW(DenoiserConfig::from_json(bad), Error);
}

// time_film starts as the network without it (its weights are zero), so the shipped weights
// carry over; once its weights move, the noise level scales each frame's own x_t token.
TEST(Denoiser, TimeFilmStartsAsThePlainNetworkAndThenModulatesTheFrames) {
  torch::NoGradGuard no_grad;
  Denoiser plain = make_eval_model();
  DenoiserConfig c = small_config();
  c.time_film = true;
  Denoiser film = with_weights_of(plain, c);
  EXPECT_EQ(film->named_parameters(true).size(), plain->named_parameters(true).size() + 2);
  const torch::Tensor x_t = randn({3, 9, kD}), text = randn({3, kText}), past = randn({3, kPast, kD});
  const torch::Tensor t = steps({0, 500, 999});
  EXPECT_LT(max_abs(film->forward(x_t, t, text, past) - plain->forward(x_t, t, text, past)), kSame);
  auto params = film->named_parameters(true);
  params["time_film.weight"].normal_(0.0, 0.5);
  const torch::Tensor moved = film->forward(x_t, t, text, past);
  EXPECT_GT(max_abs(moved - plain->forward(x_t, t, text, past)), 1e-3);
  // Each row's own timestep, as before: a row alone gives what it gives in the batch.
  const torch::Tensor alone =
      film->forward(x_t.slice(0, 1, 2), t.slice(0, 1, 2), text.slice(0, 1, 2), past.slice(0, 1, 2));
  EXPECT_LT(max_abs(alone[0] - moved[1]), kSame);
}

TEST(Denoiser, TimeFilmIsOffByDefaultAndWrittenOnlyWhenOn) {
  DenoiserConfig c = small_config();
  EXPECT_FALSE(c.time_film);
  EXPECT_FALSE(c.to_json().contains("time_film"));
  c.time_film = true;
  EXPECT_EQ(c.to_json()["time_film"], true);
  EXPECT_TRUE(DenoiserConfig::from_json(c.to_json()).time_film);
  nlohmann::json bad = c.to_json();
  bad["time_film"] = "yes";
  EXPECT_THROW(DenoiserConfig::from_json(bad), Error);
}

// The learned filter starts as the plain network (its weights are zero, so a trained x0 network
// carries over); its taps then correct F from x_t's residual r = x_t - sqrt(abar_t) F, per feature,
// over neighbouring frames, with each row's own filter and nothing from padding frames.
TEST(Denoiser, LearnedFilterStartsAsThePlainNetworkAndThenCorrectsFromXtsResidual) {
  torch::NoGradGuard no_grad;
  Denoiser plain = make_eval_model();
  DenoiserConfig c = small_config();
  c.learned_filter_taps = 3;
  Denoiser filtered = with_weights_of(plain, c);
  EXPECT_EQ(filtered->named_parameters(true).size(), plain->named_parameters(true).size() + 2);
  EXPECT_EQ(plain->named_buffers(true).size(), filtered->named_buffers(true).size());  // no new buffer
  const torch::Tensor x_t = randn({3, 9, kD}), text = randn({3, kText}), past = randn({3, kPast, kD});
  const torch::Tensor t = steps({0, 500, 999});
  const torch::Tensor f = plain->forward(x_t, t, text, past);
  EXPECT_LT(max_abs(filtered->forward(x_t, t, text, past) - f), kSame);

  // Taps (0.25, 0.5, 0.25) on every feature, whatever the condition: x0_hat = F + taps * r.
  auto params = filtered->named_parameters(true);
  params["learned_filter.bias"].copy_(torch::tensor({0.25f, 0.5f, 0.25f}).repeat({kD}));
  const torch::Tensor out = filtered->forward(x_t, t, text, past);
  const Schedule s = make_schedule(cosine_betas(1000));
  for (int64_t row = 0; row < 3; ++row) {
    const double sqrt_abar = std::sqrt(s.alphas_cumprod[size_t(t[row].item<int64_t>())]);
    const torch::Tensor r = x_t[row] - sqrt_abar * f[row];  // [T, D]
    const torch::Tensor padded =
        torch::cat({torch::zeros_like(r.slice(0, 0, 1)), r, torch::zeros_like(r.slice(0, 0, 1))});
    const torch::Tensor expected =
        f[row] + 0.25 * padded.slice(0, 0, 9) + 0.5 * padded.slice(0, 1, 10) + 0.25 * padded.slice(0, 2, 11);
    EXPECT_LT(max_abs(out[row] - expected), kSame) << "row " << row;
  }

  // Taps chosen by the condition: a row alone gives what it gives in the batch, and padding
  // frames (even NaN) do not reach the real frames through the filter.
  params["learned_filter.weight"].normal_(0.0, 0.3);
  const torch::Tensor moved = filtered->forward(x_t, t, text, past);
  EXPECT_GT(max_abs(moved - out), 1e-3);
  const torch::Tensor alone =
      filtered->forward(x_t.slice(0, 1, 2), t.slice(0, 1, 2), text.slice(0, 1, 2), past.slice(0, 1, 2));
  EXPECT_LT(max_abs(alone[0] - moved[1]), kSame);
  const torch::Tensor mask =
      torch::cat({torch::ones({3, 9}), torch::zeros({3, 4})}, 1).to(torch::kBool).to(test_device());
  const torch::Tensor garbage =
      torch::cat({x_t, torch::full({3, 4, kD}, std::numeric_limits<float>::quiet_NaN()).to(test_device())}, 1);
  EXPECT_LT(max_abs(filtered->forward(garbage, t, text, past, {}, mask).slice(1, 0, 9) - moved), kSame);
  EXPECT_THROW(filtered->forward(x_t, steps({0, 500, 1000}), text, past), Error);
}

// Gated by sd, the learned filter's correction is the Wiener blend's gain times its taps: with the
// identity as its taps it is the plain blend (skip_data_std = sd) of the same weights.
TEST(Denoiser, LearnedFilterGatedBySdWithIdentityTapsIsTheWienerBlend) {
  torch::NoGradGuard no_grad;
  Denoiser plain = make_eval_model();
  DenoiserConfig c = small_config();
  c.learned_filter_taps = 3;
  c.learned_filter_data_std = 0.22;
  Denoiser gated = with_weights_of(plain, c);
  gated->named_parameters(true)["learned_filter.bias"].copy_(torch::tensor({0.0f, 1.0f, 0.0f}).repeat({kD}));
  DenoiserConfig b = small_config();
  b.skip_data_std = 0.22;
  Denoiser blend = with_weights_of(plain, b);
  const torch::Tensor x_t = randn({4, 9, kD}), text = randn({4, kText}), past = randn({4, kPast, kD});
  const torch::Tensor t = steps({0, 100, 500, 999});
  EXPECT_LT(max_abs(gated->forward(x_t, t, text, past) - blend->forward(x_t, t, text, past)), 1e-4);
}

// The time basis adds W_time sin(t) to the taps: zero at the start (the same output), then the
// taps differ by noise level through it alone, each row with its own.
TEST(Denoiser, LearnedFilterTimeBasisStartsAtZeroAndThenShapesTheTapsByNoiseLevel) {
  torch::NoGradGuard no_grad;
  Denoiser plain = make_eval_model();
  DenoiserConfig c = small_config();
  c.learned_filter_taps = 3;
  Denoiser filtered = with_weights_of(plain, c);
  c.learned_filter_time_basis = true;
  Denoiser timed = with_weights_of(filtered, c);
  EXPECT_EQ(timed->named_parameters(true).size(), filtered->named_parameters(true).size() + 1);  // no bias
  const torch::Tensor x_t = randn({3, 9, kD}), text = randn({3, kText}), past = randn({3, kPast, kD});
  const torch::Tensor t = steps({10, 500, 900});
  EXPECT_LT(max_abs(timed->forward(x_t, t, text, past) - plain->forward(x_t, t, text, past)), kSame);
  timed->named_parameters(true)["learned_filter_time.weight"].normal_(0.0, 0.3);
  const torch::Tensor moved = timed->forward(x_t, t, text, past);
  EXPECT_GT(max_abs(moved - plain->forward(x_t, t, text, past)), 1e-3);
  const torch::Tensor alone =
      timed->forward(x_t.slice(0, 2, 3), t.slice(0, 2, 3), text.slice(0, 2, 3), past.slice(0, 2, 3));
  EXPECT_LT(max_abs(alone[0] - moved[2]), kSame);
  // Only the noise level reaches the taps through it: another timestep, other taps.
  EXPECT_GT(max_abs(timed->forward(x_t, steps({11, 500, 900}), text, past)[0] - moved[0]), 1e-4);
}

TEST(Denoiser, LearnedFilterIsCheckedAndWrittenOnlyWhenOn) {
  DenoiserConfig c = small_config();
  EXPECT_EQ(c.learned_filter_taps, 0);
  EXPECT_FALSE(c.to_json().contains("learned_filter_taps"));
  c.learned_filter_taps = 5;
  EXPECT_EQ(c.to_json()["learned_filter_taps"], 5);
  EXPECT_EQ(DenoiserConfig::from_json(c.to_json()).learned_filter_taps, 5);
  for (const nlohmann::json& v : {nlohmann::json(4), nlohmann::json(-1), nlohmann::json(33), nlohmann::json("5")}) {
    nlohmann::json bad = c.to_json();
    bad["learned_filter_taps"] = v;
    EXPECT_THROW(DenoiserConfig::from_json(bad), Error) << v.dump();
  }
  nlohmann::json two = c.to_json();
  two["input_skip"] = true;  // both mix x_t into the output
  EXPECT_THROW(DenoiserConfig::from_json(two), Error);
  EXPECT_FALSE(c.to_json().contains("learned_filter_data_std"));
  c.learned_filter_data_std = 0.22;
  EXPECT_DOUBLE_EQ(DenoiserConfig::from_json(c.to_json()).learned_filter_data_std, 0.22);
  for (const nlohmann::json& v : {nlohmann::json(-0.1), nlohmann::json(11), nlohmann::json("0.2")}) {
    nlohmann::json bad = c.to_json();
    bad["learned_filter_data_std"] = v;
    EXPECT_THROW(DenoiserConfig::from_json(bad), Error) << v.dump();
  }
  nlohmann::json ungated_off = c.to_json();
  ungated_off.erase("learned_filter_taps");  // a gate without its filter
  EXPECT_THROW(DenoiserConfig::from_json(ungated_off), Error);
  c.learned_filter_time_basis = true;
  EXPECT_TRUE(DenoiserConfig::from_json(c.to_json()).learned_filter_time_basis);
  nlohmann::json basis_alone = c.to_json();
  basis_alone.erase("learned_filter_taps");
  basis_alone.erase("learned_filter_data_std");
  EXPECT_THROW(DenoiserConfig::from_json(basis_alone), Error);
  nlohmann::json not_bool = c.to_json();
  not_bool["learned_filter_time_basis"] = 1;
  EXPECT_THROW(DenoiserConfig::from_json(not_bool), Error);
}

// The correction net starts as the plain network (its linear path and output are zero); then
// x0_hat = F + sd sqrt(c_t) N(c_in r, F, z_t) with r = x_t - sqrt(abar_t) F, its linear path mixing
// features over neighbouring frames, each row on its own and nothing from padding frames.
TEST(Denoiser, CorrectionNetStartsAsThePlainNetworkAndThenCorrectsFromXtsResidual) {
  torch::NoGradGuard no_grad;
  Denoiser plain = make_eval_model();
  DenoiserConfig c = small_config();
  c.correction_net_width = 8;
  c.correction_net_frames = 3;
  c.correction_net_data_std = 0.3;
  Denoiser corrected = with_weights_of(plain, c);
  EXPECT_EQ(plain->named_buffers(true).size(), corrected->named_buffers(true).size());  // no new buffer
  const torch::Tensor x_t = randn({3, 9, kD}), text = randn({3, kText}), past = randn({3, kPast, kD});
  const torch::Tensor t = steps({0, 500, 999});
  const torch::Tensor f = plain->forward(x_t, t, text, past);
  EXPECT_LT(max_abs(corrected->forward(x_t, t, text, past) - f), kSame);

  // The linear path alone: feature 0 of the frame before plus twice feature 1 of the frame after,
  // into feature 2; the F half of its input unused.
  auto params = corrected->named_parameters(true);
  torch::Tensor w = params["correction_net.linear.weight"];  // [D, 2D, 3]
  w[2][0][0] = 1.0;
  w[2][1][2] = 2.0;
  const torch::Tensor out = corrected->forward(x_t, t, text, past);
  const Schedule s = make_schedule(cosine_betas(1000));
  for (int64_t row = 0; row < 3; ++row) {
    const double abar = s.alphas_cumprod[size_t(t[row].item<int64_t>())], sd = 0.3;
    const double c_t = abar * sd * sd / (abar * sd * sd + 1.0 - abar);
    const double c_in = 1.0 / std::sqrt(abar * sd * sd + 1.0 - abar), c_out = sd * std::sqrt(c_t);
    const torch::Tensor u = c_in * (x_t[row] - std::sqrt(abar) * f[row]);  // [T, D]
    torch::Tensor expected = f[row].clone();
    expected.slice(0, 1, 9).select(1, 2) += c_out * u.slice(0, 0, 8).select(1, 0);
    expected.slice(0, 0, 8).select(1, 2) += c_out * 2.0 * u.slice(0, 1, 9).select(1, 1);
    EXPECT_LT(max_abs(out[row] - expected), 1e-4) << "row " << row;
  }

  // Every weight moved: a row alone gives what it gives in the batch, and padding frames (even
  // NaN) do not reach the real frames through the net.
  for (auto& p : corrected->named_parameters(true))
    if (p.key().rfind("correction_net.", 0) == 0) p.value().normal_(0.0, 0.3);
  const torch::Tensor moved = corrected->forward(x_t, t, text, past);
  EXPECT_GT(max_abs(moved - out), 1e-3);
  const torch::Tensor alone =
      corrected->forward(x_t.slice(0, 1, 2), t.slice(0, 1, 2), text.slice(0, 1, 2), past.slice(0, 1, 2));
  EXPECT_LT(max_abs(alone[0] - moved[1]), 1e-4);
  const torch::Tensor mask =
      torch::cat({torch::ones({3, 9}), torch::zeros({3, 4})}, 1).to(torch::kBool).to(test_device());
  const torch::Tensor garbage =
      torch::cat({x_t, torch::full({3, 4, kD}, std::numeric_limits<float>::quiet_NaN()).to(test_device())}, 1);
  EXPECT_LT(max_abs(corrected->forward(garbage, t, text, past, {}, mask).slice(1, 0, 9) - moved), 1e-4);
  // The text reaches the hidden channels: another text, another correction of the same F.
  const torch::Tensor other_text = randn({3, kText});
  EXPECT_GT(
      max_abs((corrected->forward(x_t, t, other_text, past) - plain->forward(x_t, t, other_text, past)) - (moved - f)),
      1e-4);
}

// Its preconditioning: N = u (the linear path's centre tap the identity on the scaled residual) is
// the plain Wiener blend (skip_data_std = sd) of the same weights.
TEST(Denoiser, CorrectionNetPassingItsScaledResidualIsTheWienerBlend) {
  torch::NoGradGuard no_grad;
  Denoiser plain = make_eval_model();
  DenoiserConfig c = small_config();
  c.correction_net_width = 8;
  c.correction_net_data_std = 0.22;
  Denoiser corrected = with_weights_of(plain, c);
  torch::Tensor w = corrected->named_parameters(true)["correction_net.linear.weight"];  // [D, 2D, 5]
  for (int64_t d = 0; d < kD; ++d) w[d][d][2] = 1.0;
  DenoiserConfig b = small_config();
  b.skip_data_std = 0.22;
  Denoiser blend = with_weights_of(plain, b);
  const torch::Tensor x_t = randn({4, 9, kD}), text = randn({4, kText}), past = randn({4, kPast, kD});
  const torch::Tensor t = steps({0, 100, 500, 999});
  EXPECT_LT(max_abs(corrected->forward(x_t, t, text, past) - blend->forward(x_t, t, text, past)), 1e-4);
}

// correction_net_max_t: the same weights correct below the cutoff and leave F alone at and above it.
TEST(Denoiser, CorrectionNetMaxTLeavesTheHighNoiseLevelsToTheNetwork) {
  torch::NoGradGuard no_grad;
  Denoiser plain = make_eval_model();
  DenoiserConfig c = small_config();
  c.correction_net_width = 8;
  Denoiser everywhere = with_weights_of(plain, c);
  for (auto& p : everywhere->named_parameters(true))
    if (p.key().rfind("correction_net.", 0) == 0) p.value().normal_(0.0, 0.3);
  c.correction_net_max_t = 400;
  Denoiser cut = with_weights_of(everywhere, c);
  const torch::Tensor x_t = randn({4, 9, kD}), text = randn({4, kText}), past = randn({4, kPast, kD});
  const torch::Tensor t = steps({0, 399, 400, 999});
  const torch::Tensor a = everywhere->forward(x_t, t, text, past), b = cut->forward(x_t, t, text, past),
                      f = plain->forward(x_t, t, text, past);
  EXPECT_GT(max_abs(a - f), 1e-3);
  EXPECT_LT(max_abs(b.slice(0, 0, 2) - a.slice(0, 0, 2)), kSame);
  EXPECT_LT(max_abs(b.slice(0, 2, 4) - f.slice(0, 2, 4)), kSame);
}

TEST(Denoiser, CorrectionNetIsCheckedAndWrittenOnlyWhenOn) {
  DenoiserConfig c = small_config();
  EXPECT_FALSE(c.to_json().contains("correction_net_width"));
  EXPECT_FALSE(c.to_json().contains("correction_net_frames"));
  c.correction_net_width = 16;
  c.correction_net_frames = 7;
  c.correction_net_data_std = 0.5;
  const DenoiserConfig back = DenoiserConfig::from_json(c.to_json());
  EXPECT_EQ(back.correction_net_width, 16);
  EXPECT_EQ(back.correction_net_frames, 7);
  EXPECT_DOUBLE_EQ(back.correction_net_data_std, 0.5);
  EXPECT_FALSE(c.to_json().contains("correction_net_max_t"));
  c.correction_net_max_t = 250;
  EXPECT_EQ(DenoiserConfig::from_json(c.to_json()).correction_net_max_t, 250);
  const std::vector<std::pair<std::string, nlohmann::json>> bad_values = {
      {"correction_net_width", -1},   {"correction_net_width", 2000},  {"correction_net_width", "16"},
      {"correction_net_frames", 4},   {"correction_net_frames", 17},   {"correction_net_frames", 0},
      {"correction_net_data_std", 0}, {"correction_net_data_std", 11}, {"correction_net_data_std", "0.2"},
      {"correction_net_max_t", -1},   {"correction_net_max_t", 1001}};
  for (const auto& [key, v] : bad_values) {
    nlohmann::json bad = c.to_json();
    bad[key] = v;
    EXPECT_THROW(DenoiserConfig::from_json(bad), Error) << key << " = " << v.dump();
  }
  for (const char* key : {"correction_net_frames", "correction_net_data_std", "correction_net_max_t"}) {
    nlohmann::json alone = small_config().to_json();  // shaping a net that is off
    alone[key] = c.to_json()[key];
    EXPECT_THROW(DenoiserConfig::from_json(alone), Error) << key;
  }
  for (const auto& [key, v] : std::vector<std::pair<std::string, nlohmann::json>>{
           {"learned_filter_taps", 5}, {"input_skip", true}, {"skip_data_std", 0.2}}) {
    nlohmann::json two = c.to_json();  // both correct the output from x_t
    two[key] = v;
    EXPECT_THROW(DenoiserConfig::from_json(two), Error) << key;
  }
}

// The Wiener blend: x0_hat = c x_t / sqrt(abar) + (1 - c) F, c = sd^2 / (sigma^2 + sd^2); F is the
// same weights' plain output, so at high noise the blend is the x0 network and at low noise x_t.
TEST(Denoiser, SkipDataStdBlendsXtByTheNoiseToDataRatio) {
  torch::NoGradGuard no_grad;
  Denoiser plain = make_eval_model();
  DenoiserConfig c = small_config();
  c.skip_data_std = 0.2;
  Denoiser blend = with_weights_of(plain, c);
  const torch::Tensor x_t = randn({4, 9, kD}), text = randn({4, kText}), past = randn({4, kPast, kD});
  const torch::Tensor t = steps({0, 100, 500, 999});
  const torch::Tensor f = plain->forward(x_t, t, text, past), out = blend->forward(x_t, t, text, past);
  const Schedule s = make_schedule(cosine_betas(1000));
  std::vector<double> weight_on_xt;
  for (int64_t row = 0; row < 4; ++row) {
    const double abar = s.alphas_cumprod[size_t(t[row].item<int64_t>())];
    const double sigma2 = (1.0 - abar) / abar, w = 0.04 / (sigma2 + 0.04);
    weight_on_xt.push_back(w);
    const torch::Tensor expected = w * x_t[row] / std::sqrt(abar) + (1.0 - w) * f[row];
    EXPECT_LT(max_abs(out[row] - expected), kSame) << "row " << row;
  }
  EXPECT_GT(weight_on_xt[0], 0.99);  // t = 0: x_t itself
  EXPECT_LT(weight_on_xt[2], 0.05);  // t = 500: sigma = 1 >> sd, nearly the x0 network
  EXPECT_LT(max_abs(out[3] - f[3]), 1e-3 * (1.0 + max_abs(f[3])) + 1e-3 * max_abs(x_t[3]));
  EXPECT_THROW(blend->forward(x_t, steps({0, 1, 2, 1000}), text, past), Error);
  EXPECT_EQ(plain->named_buffers(true).size(), blend->named_buffers(true).size());
}

// The smoothed blend, against a plain loop: x0_hat = F + G_w * (c (x_t / sqrt(abar) - F)), G_w a
// Gaussian of w = W sigma / sqrt(sigma^2 + sd^2) frames cut at 3 W, normalised over real frames,
// with the root's own sd on features 0..2.
TEST(Denoiser, SkipSmoothFramesLowPassesTheBlendsCorrectionOverRealFrames) {
  torch::NoGradGuard no_grad;
  Denoiser plain = make_eval_model();
  DenoiserConfig c = small_config();
  c.skip_data_std = 0.3;
  c.skip_root_data_std = 0.1;
  c.skip_smooth_frames = 2.0;
  Denoiser smooth = with_weights_of(plain, c);
  const int64_t frames = 15;
  const torch::Tensor x_t = randn({3, frames, kD}), text = randn({3, kText}), past = randn({3, kPast, kD});
  const torch::Tensor t = steps({0, 60, 400});
  const torch::Tensor mask = torch::ones({3, frames}).to(torch::kBool).to(test_device());
  mask[1].slice(0, 11).fill_(false);  // row 1: 11 real frames
  const torch::Tensor f = plain->forward(x_t, t, text, past, {}, mask).cpu().to(torch::kFloat64);
  const torch::Tensor out = smooth->forward(x_t, t, text, past, {}, mask).cpu().to(torch::kFloat64);
  const torch::Tensor x = x_t.cpu().to(torch::kFloat64);
  const Schedule s = make_schedule(cosine_betas(1000));
  const int radius = 6;  // ceil(3 W)
  for (int64_t row = 0; row < 3; ++row) {
    const double abar = s.alphas_cumprod[size_t(t[row].item<int64_t>())];
    const double sigma2 = (1.0 - abar) / abar;
    const int64_t real = row == 1 ? 11 : frames;
    for (int64_t d = 0; d < kD; ++d) {
      const double sd2 = d < 3 ? 0.01 : 0.09, w_on_xt = sd2 / (sigma2 + sd2);
      const double width = 2.0 * std::sqrt(sigma2 / (sigma2 + sd2));
      for (int64_t i = 0; i < real; ++i) {
        double sum = 0, mass = 0;
        for (int64_t j = std::max<int64_t>(0, i - radius); j <= std::min<int64_t>(real - 1, i + radius); ++j) {
          const double k = std::exp(-0.5 * double((i - j) * (i - j)) / std::max(width * width, 1e-6));
          sum += k * w_on_xt * (x[row][j][d].item<double>() / std::sqrt(abar) - f[row][j][d].item<double>());
          mass += k;
        }
        EXPECT_NEAR(out[row][i][d].item<double>(), f[row][i][d].item<double>() + sum / mass,
                    kSame * (1.0 + max_abs(x[row])))
            << "row " << row << " frame " << i << " feature " << d;
      }
    }
  }
  // t = 0: sigma ~ 0.006, w ~ 0.04 frames, so nothing is smoothed and the output is x_t itself.
  EXPECT_LT(max_abs(out[0].slice(1, 3) - x[0].slice(1, 3)), 0.01 * (1.0 + max_abs(x[0])));
  EXPECT_EQ(plain->named_buffers(true).size(), smooth->named_buffers(true).size());
}

// What the smoothing is for: a frame-to-frame zigzag added to x_t at low noise reaches x0_hat
// through the plain blend (c ~ 0.9 at t = 50) and hardly at all through the smoothed one, while a
// slow pattern passes both alike.
TEST(Denoiser, SkipSmoothFramesRemovesAZigzagAndKeepsASlowPattern) {
  torch::NoGradGuard no_grad;
  Denoiser plain = make_eval_model();
  DenoiserConfig c = small_config();
  c.skip_data_std = 0.3;
  Denoiser blend = with_weights_of(plain, c);
  c.skip_smooth_frames = 3.0;
  Denoiser smooth = with_weights_of(plain, c);
  const int64_t frames = 40;
  const torch::Tensor x_t = randn({1, frames, kD}), text = randn({1, kText}), past = randn({1, kPast, kD});
  const torch::Tensor t = steps({50});
  const torch::Tensor n = torch::arange(frames, torch::kFloat64);
  auto gain = [&](Denoiser& m, const torch::Tensor& pattern) {
    const torch::Tensor e = (0.01 * pattern).view({1, frames, 1}).expand({1, frames, kD}).to(torch::kFloat32);
    const torch::Tensor d = (m->forward(x_t + e.to(test_device()), t, text, past) - m->forward(x_t, t, text, past));
    return (d.cpu().to(torch::kFloat64) * e.to(torch::kFloat64)).sum().item<double>() /
           e.to(torch::kFloat64).square().sum().item<double>();
  };
  const torch::Tensor zigzag = 1.0 - 2.0 * torch::remainder(n, 2.0);  // period 2
  const torch::Tensor slow = torch::sin(n * (2.0 * M_PI / 40.0));     // period 40
  EXPECT_GT(gain(blend, zigzag), 0.7);
  EXPECT_LT(gain(smooth, zigzag), 0.05 + std::abs(gain(plain, zigzag)));
  EXPECT_GT(gain(smooth, slow), 0.8 * gain(blend, slow));
}

TEST(Denoiser, SkipSmoothFramesIsCheckedAndWrittenOnlyWhenOn) {
  DenoiserConfig c = small_config();
  EXPECT_EQ(c.skip_smooth_frames, 0.0);
  c.skip_data_std = 0.3;
  EXPECT_FALSE(c.to_json().contains("skip_smooth_frames"));
  c.skip_smooth_frames = 3;
  EXPECT_DOUBLE_EQ(DenoiserConfig::from_json(c.to_json()).skip_smooth_frames, 3.0);
  nlohmann::json bad = c.to_json();
  bad["skip_smooth_frames"] = -1;
  EXPECT_THROW(DenoiserConfig::from_json(bad), Error);
  bad["skip_smooth_frames"] = 31;
  EXPECT_THROW(DenoiserConfig::from_json(bad), Error);
  bad = c.to_json();
  bad.erase("skip_data_std");  // it smooths the blend: alone it is refused
  EXPECT_THROW(DenoiserConfig::from_json(bad), Error);
  EXPECT_FALSE(c.to_json().contains("skip_root_data_std"));  // the root's own sd, likewise
  c.skip_root_data_std = 0.1;
  EXPECT_DOUBLE_EQ(DenoiserConfig::from_json(c.to_json()).skip_root_data_std, 0.1);
  bad = c.to_json();
  bad["skip_root_data_std"] = -0.1;
  EXPECT_THROW(DenoiserConfig::from_json(bad), Error);
  bad = c.to_json();
  bad.erase("skip_data_std");
  bad.erase("skip_smooth_frames");
  EXPECT_THROW(DenoiserConfig::from_json(bad), Error);
}

TEST(Denoiser, SkipDataStdIsCheckedAndWrittenOnlyWhenOn) {
  DenoiserConfig c = small_config();
  EXPECT_EQ(c.skip_data_std, 0.0);
  EXPECT_FALSE(c.to_json().contains("skip_data_std"));
  c.skip_data_std = 0.22;
  EXPECT_DOUBLE_EQ(DenoiserConfig::from_json(c.to_json()).skip_data_std, 0.22);
  nlohmann::json bad = c.to_json();
  bad["skip_data_std"] = -0.1;
  EXPECT_THROW(DenoiserConfig::from_json(bad), Error);
  bad["skip_data_std"] = "0.2";
  EXPECT_THROW(DenoiserConfig::from_json(bad), Error);
  bad = c.to_json();
  bad["input_skip"] = true;  // two skips at once
  EXPECT_THROW(DenoiserConfig::from_json(bad), Error);
}

// pre_ln: with every layer's output projections at zero the stack is its residual stream alone, so
// a frame's x0_hat is W_out (W_in x_t + position) + b: affine in that frame's own x_t, blind to the
// other frames, the text, the noise level and the past. A final norm (or post-LN) would break both.
TEST(Denoiser, PreLnStackCarriesXtToTheOutputThroughItsResidualStream) {
  torch::NoGradGuard no_grad;
  DenoiserConfig c = small_config();
  c.pre_ln = true;
  torch::manual_seed(3);
  Denoiser m(c);
  m->to(test_device());
  m->eval();
  auto params = m->named_parameters(true);
  EXPECT_FALSE(params.contains("encoder.layers.0.linear1.weight"));
  for (int layer = 0; layer < c.num_layers; ++layer)
    for (const char* name : {"self_attn.out_proj.weight", "self_attn.out_proj.bias", "linear2.weight", "linear2.bias"})
      params["pre_ln_encoder.layers." + std::to_string(layer) + "." + name].zero_();
  const torch::Tensor x = randn({2, 9, kD}), dx = randn({2, 9, kD});
  const torch::Tensor out = m->forward(x, steps({10, 700}), randn({2, kText}), randn({2, kPast, kD}));
  const torch::Tensor moved = m->forward(x + dx, steps({900, 3}), randn({2, kText}), randn({2, kPast, kD}));
  const torch::Tensor map = params["output_proj.weight"].matmul(params["input_proj.weight"]);  // [D, D]
  EXPECT_LT(max_abs(moved - out - dx.matmul(map.t())), kSame);
  // With its layers on, the frames see each other and the conditions again, and padding still not.
  for (auto& p : params) p.value().normal_(0.0, 0.2);
  const torch::Tensor x2 = x.clone();
  x2.select(1, 8).add_(1.0);
  const torch::Tensor t = steps({10, 700}), text = randn({2, kText}), past = randn({2, kPast, kD});
  EXPECT_GT(max_abs(m->forward(x2, t, text, past).slice(1, 0, 8) - m->forward(x, t, text, past).slice(1, 0, 8)), 1e-4);
  const torch::Tensor mask =
      torch::cat({torch::ones({2, 9}), torch::zeros({2, 4})}, 1).to(torch::kBool).to(test_device());
  const torch::Tensor nan_padded =
      torch::cat({x, torch::full({2, 4, kD}, std::numeric_limits<float>::quiet_NaN()).to(test_device())}, 1);
  EXPECT_LT(max_abs(m->forward(nan_padded, t, text, past, {}, mask).slice(1, 0, 9) - m->forward(x, t, text, past)),
            kSame);
}

TEST(Denoiser, PreLnIsOffByDefaultAndWrittenOnlyWhenOn) {
  DenoiserConfig c = small_config();
  EXPECT_FALSE(c.pre_ln);
  EXPECT_FALSE(c.to_json().contains("pre_ln"));
  c.pre_ln = true;
  EXPECT_EQ(c.to_json()["pre_ln"], true);
  EXPECT_TRUE(DenoiserConfig::from_json(c.to_json()).pre_ln);
  nlohmann::json bad = c.to_json();
  bad["pre_ln"] = 1;
  EXPECT_THROW(DenoiserConfig::from_json(bad), Error);
}

}  // namespace
}  // namespace pcmdm
