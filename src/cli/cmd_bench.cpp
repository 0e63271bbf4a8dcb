// pcmdm bench: one table, every figure from the same run (issue "Performance").
//   1. the machine's limit: sgemm FLOP/s at the denoiser's own matrix shapes
//   2. the denoiser's forward: tokens/s and achieved FLOP/s as a fraction of (1)
//   3. the standard workload: 3 prompts x 3 s at 30 fps, compositional sampling, CFG 2
//   4. the same workload run the way the reference implementation runs it (every window and every
//      CFG branch its own forward call, the CLIP text tower re-run at every call), the ratio, and
//      what each change from that loop to ours buys on its own.
//   5. the shipped model as users meet it: the README's 3-prompt demo (`pcmdm generate`) and the
//      viewer's "type the next action" (one appended segment of a `pcmdm serve` session).
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <tuple>

#include "cli/command.h"
#include "cli/device.h"
#include "cli/cpu_threads.h"
#include "diffusion/gaussian_diffusion.h"
#include "model/denoiser.h"
#include "model/paper_size_config.h"
#include "sampling/compositional_sampler.h"
#include "sampling/guided_denoiser.h"
#include "sampling/stream_generator.h"
#include "serve/stream_session.h"
#include "text/clip_text_model.h"
#include "util/error.h"
#include "util/heap_policy.h"

namespace pcmdm::cli {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Peak resident memory since the last reset (Linux: VmHWM, reset by writing 5 to clear_refs).
void reset_peak_memory() { std::ofstream("/proc/self/clear_refs") << "5"; }
double peak_memory_mib() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmHWM:") {
      double kib = 0;
      in >> kib;
      return kib / 1024.0;
    }
  }
  return 0;
}

void synchronize(torch::Device device) {
  if (device.is_cuda()) torch::cuda::synchronize();
}

// FLOPs of one denoiser forward over `batch` sequences of `tokens` tokens (multiply-add = 2).
double denoiser_flops(const DenoiserConfig& c, int64_t batch, int64_t tokens) {
  const double L = c.latent_dim, F = c.ff_dim, S = double(tokens);
  const double per_layer = 2 * S * L * 3 * L + 2 * 2 * S * S * L + 2 * S * L * L + 2 * 2 * S * L * F;
  return batch * (c.num_layers * per_layer + 2 * S * c.feature_dim * L * 2);
}

// (1): the GEMMs a forward runs, [B*S, L] x [L, N] for N in {3L, L, F} and [B*S, F] x [F, L].
double sgemm_flops_per_second(const DenoiserConfig& c, int64_t rows, torch::Device device, double min_seconds) {
  auto opts = torch::dtype(torch::kFloat32).device(device);
  std::vector<std::pair<torch::Tensor, torch::Tensor>> shapes = {
      {torch::randn({rows, c.latent_dim}, opts), torch::randn({c.latent_dim, 3 * c.latent_dim}, opts)},
      {torch::randn({rows, c.latent_dim}, opts), torch::randn({c.latent_dim, c.latent_dim}, opts)},
      {torch::randn({rows, c.latent_dim}, opts), torch::randn({c.latent_dim, c.ff_dim}, opts)},
      {torch::randn({rows, c.ff_dim}, opts), torch::randn({c.ff_dim, c.latent_dim}, opts)}};
  double flops = 0;
  for (auto& [a, b] : shapes) flops += 2.0 * a.size(0) * a.size(1) * b.size(1);
  for (auto& [a, b] : shapes) torch::mm(a, b);  // warm-up
  synchronize(device);
  int reps = 0;
  auto t0 = Clock::now();
  do {
    for (auto& [a, b] : shapes) torch::mm(a, b);
    synchronize(device);
    ++reps;
  } while (seconds_since(t0) < min_seconds);
  return flops * reps / seconds_since(t0);
}

struct ForwardTiming {
  double seconds_per_call, tokens_per_second, flops_per_second;
};

ForwardTiming time_forward(Denoiser& net, int64_t batch, int64_t frames, torch::Device device, double min_seconds) {
  const auto& c = net->config();
  auto x = torch::randn({batch, frames, c.feature_dim}, torch::device(device));
  auto t = torch::full({batch}, 500, torch::dtype(torch::kLong).device(device));
  auto text = torch::randn({batch, c.text_dim}, torch::device(device));
  torch::Tensor past;
  if (c.past_frames > 0) past = torch::randn({batch, c.past_frames, c.feature_dim}, torch::device(device));
  net->forward(x, t, text, past);
  synchronize(device);
  int reps = 0;
  auto t0 = Clock::now();
  do {
    net->forward(x, t, text, past);
    synchronize(device);
    ++reps;
  } while (seconds_since(t0) < min_seconds);
  const double per_call = seconds_since(t0) / reps;
  const int64_t tokens = frames + (c.past_frames > 0 ? c.past_frames + 2 : 1);
  return {per_call, batch * tokens / per_call, denoiser_flops(c, batch, tokens) / per_call};
}

// The paper's text encoder as the reference implementation runs it: CLIP ViT-B/32's text tower
// (random weights: the speed is the same) over 77 tokens per prompt, as MDM's encode_text does.
class ClipPromptEncoder {
 public:
  ClipPromptEncoder(size_t prompts, torch::Device device) : tower_(ClipTextConfig{}) {
    tower_->to(device);
    tower_->eval();
    const ClipTextConfig& c = tower_->config();
    ids_ = torch::zeros({int64_t(prompts), c.context_length}, torch::kLong);
    for (int64_t p = 0; p < int64_t(prompts); ++p) {  // <|startoftext|> 3 words <|endoftext|> padding
      ids_[p][0] = c.vocab_size - 2;
      for (int64_t w = 1; w <= 3; ++w) ids_[p][w] = 320 + 97 * p + w;
      ids_[p][4] = c.vocab_size - 1;
    }
    ids_ = ids_.to(device);
    embeddings_ = tower_->forward(ids_);
  }
  torch::Tensor embeddings() const { return embeddings_; }  // [P, 512], each prompt once
  torch::Tensor encode(int64_t prompt) { return tower_->forward(ids_.narrow(0, prompt, 1)); }  // again
  // Which prompt a row's (cached) embedding belongs to.
  int64_t prompt_of(const torch::Tensor& row) const {
    for (int64_t p = 0; p < embeddings_.size(0); ++p)
      if (torch::equal(embeddings_[p], row)) return p;
    throw std::logic_error("bench: a text embedding of no prompt");
  }

 private:
  ClipTextModel tower_;
  torch::Tensor ids_, embeddings_;
};

// The reference implementation's loop: each window and each CFG branch is its own forward call,
// and (with reencode_text) the text encoder runs inside every call, as MDM's forward() calls
// encode_text(y['text']) for the conditional and the unconditional branch alike.
class ReferenceLoopPredictor : public X0Predictor {
 public:
  ReferenceLoopPredictor(Denoiser net, ClipPromptEncoder& text, const GaussianDiffusion& d, double scale,
                         bool reencode_text)
      : net_(std::move(net)), text_(text), diffusion_(d), scale_(scale), reencode_text_(reencode_text) {}

  torch::Tensor predict_x0(const DenoiserInput& in, int64_t step) override {
    std::vector<torch::Tensor> rows;
    for (int64_t b = 0; b < in.x_t.size(0); ++b) {
      auto row = [&](const torch::Tensor& t) { return t.defined() ? t.narrow(0, b, 1) : t; };
      auto timesteps =
          torch::full({1}, diffusion_.model_timestep(step), torch::dtype(torch::kLong).device(in.x_t.device()));
      // MDM encodes the prompt in both branches (the unconditional one then masks it out).
      auto text = [&] { return reencode_text_ ? text_.encode(text_.prompt_of(in.text_emb[b])) : row(in.text_emb); };
      auto cond = net_->forward(row(in.x_t), timesteps, text(), row(in.past), row(in.has_past), row(in.frame_mask));
      auto uncond = net_->forward(row(in.x_t), timesteps, torch::zeros_like(text()), row(in.past), row(in.has_past),
                                  row(in.frame_mask));
      network_calls_ += 2;
      rows.push_back(uncond + scale_ * (cond - uncond));
    }
    return torch::cat(rows, 0);
  }
  int past_frames() const override { return net_->config().past_frames; }
  int feature_dim() const override { return net_->config().feature_dim; }
  int text_dim() const override { return net_->config().text_dim; }
  torch::Device device() const override { return net_->parameters().front().device(); }

 private:
  Denoiser net_;
  ClipPromptEncoder& text_;
  const GaussianDiffusion& diffusion_;
  double scale_;
  bool reencode_text_;
};

struct WorkloadResult {
  double seconds, realtime_factor, peak_mib;
  int64_t calls;
};

WorkloadResult run_workload(X0Predictor& model, int steps, bool sequential, torch::Device device,
                            const std::vector<SegmentPlan>& plan) {
  auto diffusion = GaussianDiffusion::cosine(1000, steps, device);
  AncestralReverse reverse(diffusion);
  SamplerOptions options;
  options.sequential_windows = sequential;
  CompositionalSampler sampler(options);
  NoiseSource noise(0, device);
  reset_peak_memory();
  auto t0 = Clock::now();
  auto canvas = sampler.sample(model, reverse, plan, noise);
  synchronize(device);
  const double s = seconds_since(t0);
  return {s, canvas.size(0) / 30.0 / s, peak_memory_mib(), model.network_calls()};
}

struct BenchArgs {
  bool quick = false;
  std::string device = "cpu";
  std::string model = "models/default";
  std::vector<int> steps;  // empty: 50 and 1000 (--quick: 10)
  bool long_only = false;  // only the long-segment section of the shipped model
};

// Long segments: one prompt far longer than the trained segments, as consecutive windows.
void bench_long_segments(MotionModel& model, bool quick) {
  const int long_steps = quick ? 10 : 20;
  std::printf(
      "\nLong segments: one prompt, \"walk:N\", generated as windows of at most %d frames joined by "
      "compositional sampling (%d steps, CFG 2); peak resident memory of the whole process.\n\n"
      "| seconds of motion | windows | seconds to generate | real-time factor | peak MiB | network calls |\n"
      "|---|---|---|---|---|---|\n",
      model.max_frames, long_steps);
  for (double seconds : quick ? std::vector<double>{60} : std::vector<double>{60, 600}) {
    GenerationOptions o;
    o.steps = long_steps;
    reset_peak_memory();
    auto t0 = Clock::now();
    const GeneratedMotion g = generate_stream(model, {{"walk", seconds}}, o);
    const double s = seconds_since(t0);
    std::printf("| %.0f | %d | %.2f | %.1f | %.0f | %lld |\n", seconds, g.windows[0], s, seconds / s, peak_memory_mib(),
                (long long)g.network_calls);
    std::fflush(stdout);
  }
}

void bench_shipped_model(const std::string& dir, torch::Device device, bool quick) {
  MotionModel model = MotionModel::load(dir, device);
  const std::vector<Prompt> demo = {{"walk happily", 3}, {"wave right hand", 3}, {"bow", 2}};
  const DenoiserConfig& c = model.config;
  std::printf(
      "\nShipped model `%s` (latent %d, %d layers, h = %d): the README's demo, %s -> %s -> %s (8 s), "
      "compositional, CFG 2.\n\n",
      dir.c_str(), int(c.latent_dim), int(c.num_layers), int(c.past_frames), demo[0].text.c_str(), demo[1].text.c_str(),
      demo[2].text.c_str());
  std::printf("| steps | seconds | real-time factor | network calls |\n|---|---|---|---|\n");
  for (int steps : quick ? std::vector<int>{10, 20} : std::vector<int>{20, 50, 100, 1000}) {
    GenerationOptions o;
    o.steps = steps;
    auto t0 = Clock::now();
    const GeneratedMotion g = generate_stream(model, demo, o);
    const double s = seconds_since(t0);
    const double motion_seconds = double(g.first_frames.back() + g.n_frames.back()) / g.fps;
    std::printf("| %d | %.2f | %.1f | %lld |\n", steps, s, motion_seconds / s, (long long)g.network_calls);
    std::fflush(stdout);
  }
  bench_long_segments(model, quick);
  // The viewer's default session (serve/api_requests.h SessionSettings): each prompt typed is one append.
  const SessionSettings settings;
  StreamSession session("bench", settings, model);
  std::printf(
      "\n`pcmdm serve` session, default settings (%s, %d steps, k = %d): seconds until each typed segment "
      "arrives.\n\n| segment | prompt | seconds of motion | seconds to generate |\n|---|---|---|---|\n",
      settings.sampler.c_str(), settings.steps, settings.inpaint_frames);
  for (size_t i = 0; i < demo.size(); ++i) {
    auto t0 = Clock::now();
    session.append(model, demo[i], nullptr);
    std::printf("| %zu | %s | %.0f | %.2f |\n", i + 1, demo[i].text.c_str(), demo[i].seconds, seconds_since(t0));
    std::fflush(stdout);
  }
}

void run_bench(const BenchArgs& a) {
  torch::InferenceMode inference;
  const torch::Device device = parse_device(a.device);
  const std::string threads = configure_cpu_threads();
  const double min_seconds = a.quick ? 0.5 : 2.0;
  const std::vector<int> step_counts = !a.steps.empty() ? a.steps
                                       : a.quick        ? std::vector<int>{10}
                                                        : std::vector<int>{50, 1000};
  for (int s : step_counts) check_input(s >= 1 && s <= 1000, "--steps", "step counts must lie in [1, 1000]");
  const std::vector<std::string> prompts = {"walk forward", "wave right hand", "bow"};
  if (a.long_only) {
    std::printf("pcmdm bench --long-segments (%s, %s, %s)\n", device.str().c_str(), threads.c_str(),
                heap_policy_name());
    MotionModel model = MotionModel::load(a.model, device);
    bench_long_segments(model, a.quick);
    return;
  }

  std::printf("pcmdm bench (%s, %s, %s%s)\n\n", device.str().c_str(), threads.c_str(), heap_policy_name(),
              a.quick ? ", --quick" : "");
  std::printf("| model | sgemm GFLOP/s (1) | forward ms, 6 x 97 tokens | tokens/s | GFLOP/s | of (1) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  std::vector<std::pair<std::string, int>> models = {{"paper 256/8", 256}, {"authors 512/8", 512}};
  std::map<std::string, Denoiser> nets;  // random weights (seed 0): the speed is the same
  for (auto& [name, latent] : models) {
    const DenoiserConfig c = paper_size_config(latent);
    torch::manual_seed(0);
    Denoiser net(c);
    net->to(device);
    net->eval();
    nets.emplace(name, net);
    const double limit = sgemm_flops_per_second(c, 6 * 97, device, min_seconds);
    const auto f = time_forward(net, 6, 90, device, min_seconds);
    std::printf("| %s | %.1f | %.1f | %.0f | %.1f | %.0f%% |\n", name.c_str(), limit / 1e9, f.seconds_per_call * 1e3,
                f.tokens_per_second, f.flops_per_second / 1e9, 100 * f.flops_per_second / limit);
  }
  std::printf(
      "\nStandard workload: 3 prompts x 3 s (90 frames) at 30 fps, compositional, L_Tr 2, CFG 2, CLIP "
      "ViT-B/32 text tower. Batched: one forward call per step, each prompt encoded once. Reference loop: "
      "one call per window and CFG branch, the text tower re-run in every call (MDM's forward()).\n\n");
  std::printf(
      "| model | steps | batched s | real-time factor | peak MiB | calls | reference-loop s | calls | speed-up |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  ClipPromptEncoder clip(prompts.size(), device);
  std::vector<SegmentPlan> plan;
  for (int i = 0; i < 3; ++i) plan.push_back({clip.embeddings()[i], 90});
  for (auto& [name, latent] : models) {
    Denoiser& net = nets.at(name);
    for (int steps : step_counts) {
      auto diffusion = GaussianDiffusion::cosine(1000, steps, device);
      GuidedDenoiser batched(net, diffusion, 2.0);
      auto fast = run_workload(batched, steps, false, device, plan);
      ReferenceLoopPredictor reference(net, clip, diffusion, 2.0, /*reencode_text=*/true);
      auto slow = run_workload(reference, steps, true, device, plan);
      std::printf("| %s | %d | %.2f | %.2f | %.0f | %lld | %.2f | %lld | %.2fx |\n", name.c_str(), steps, fast.seconds,
                  fast.realtime_factor, fast.peak_mib, (long long)fast.calls, slow.seconds, (long long)slow.calls,
                  slow.seconds / fast.seconds);
      std::fflush(stdout);
    }
  }

  // What each step from the reference loop to the batched sampler buys, one change at a time.
  const int steps = *std::min_element(step_counts.begin(), step_counts.end());
  const std::string name = models.front().first;
  std::printf(
      "\nFrom the reference loop to the batched sampler, one change at a time (%s, %d steps):\n\n"
      "| sampler | calls | seconds | speed-up over the row above | over the reference loop |\n"
      "|---|---|---|---|---|\n",
      name.c_str(), steps);
  Denoiser& net = nets.at(name);
  auto diffusion = GaussianDiffusion::cosine(1000, steps, device);
  ReferenceLoopPredictor reencoding(net, clip, diffusion, 2.0, true), cached(net, clip, diffusion, 2.0, false);
  GuidedDenoiser per_window(net, diffusion, 2.0), batched(net, diffusion, 2.0);
  const std::vector<std::tuple<const char*, X0Predictor*, bool>> ladder = {
      {"reference loop: a call per window and CFG branch, text tower in every call", &reencoding, true},
      {"+ each prompt encoded once", &cached, true},
      {"+ both CFG branches in one call", &per_window, true},
      {"+ all windows in one call per step (the batched sampler)", &batched, false}};
  double previous = 0, reference_seconds = 0;
  for (const auto& [label, model, sequential] : ladder) {
    const auto r = run_workload(*model, steps, sequential, device, plan);
    if (previous == 0) reference_seconds = r.seconds;
    std::printf("| %s | %lld | %.2f | %s | %.2fx |\n", label, (long long)r.calls, r.seconds,
                previous == 0 ? "" : (std::to_string(previous / r.seconds).substr(0, 4) + "x").c_str(),
                reference_seconds / r.seconds);
    std::fflush(stdout);
    previous = r.seconds;
  }
  if (a.model.empty()) return;
  if (!std::filesystem::exists(a.model + "/model.json")) {
    std::printf("\n(no model at %s: section 5 skipped; pass --model DIR)\n", a.model.c_str());
    return;
  }
  bench_shipped_model(a.model, device, a.quick);
}

void setup(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  auto* sub = app.add_subcommand("bench", "Measure sampling speed against the machine's limit and the reference loop");
  sub->add_flag("--quick", a->quick, "A short run (about a minute): 10 steps, short timings");
  sub->add_option("--device", a->device, "cpu or cuda")->capture_default_str();
  sub->add_option("--steps", a->steps, "Step counts of the standard workload (default 50 and 1000; --quick: 10)")
      ->delimiter(',');
  sub->add_option("--model", a->model, "Trained model for section 5 (the demo and a serve session); \"\" skips it")
      ->capture_default_str();
  sub->add_flag("--long-segments", a->long_only,
                "Only the long-segment section: one 60 s and one 600 s walk on --model (--quick: 60 s)");
  sub->callback([a] { run_bench(*a); });
}

}  // namespace

PCMDM_REGISTER_COMMAND(setup, 90);

}  // namespace pcmdm::cli
