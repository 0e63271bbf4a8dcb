// Where does a frame-to-frame flicker enter? (../shared/QUALITY.md; docs/QUALITY.md "The flicker")
// Two measurements on a trained model, in the normalised feature space the network sees:
//  1. A sampling trace: the reverse chain for one prompt, and at every step the zigzag of x_t and
//     of x̂_0 (sum max(0, -a_t a_{t+1}) / sum |a_t| |a_{t+1}| over the second differences a of every
//     channel; white noise 0.74, real clips 0.05-0.5, a pure period-2 signal 1.0) and the share of
//     x̂_0's temporal energy at the highest frequency (period 2).
//  2. The denoiser's response to a small temporal pattern of period P added to x_t, around real
//     validation pairs: gain g_P(t) = <x̂_0(x_t + e c_P) - x̂_0(x_t), c_P> / (e |c_P|^2), and what one
//     reverse step does to that pattern, a_P(t) = coef1_t g_P(t) + coef2_t (posterior mean, Eq. 8a's
//     mu~). An ideal denoiser removes a pattern that the data does not have (g -> 0 at high noise);
//     a product of a_P over the chain above 1 means the sampler grows it from the initial noise.
//
//   pcmdm_flicker_probe --model DIR --data FILE.pcd [--prompt TEXT] [--frames N] [--steps N] [--seed S]
#include <torch/torch.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "data/dataset_file.h"
#include "diffusion/gaussian_diffusion.h"
#include "model/motion_model.h"
#include "sampling/guided_denoiser.h"
#include "probe_args.h"
#include "cli/cpu_threads.h"
#include "util/error.h"

namespace {

using namespace pcmdm;

// x [T, D]: zigzag of the second differences over all channels.
double zigzag(const torch::Tensor& x) {
  const torch::Tensor a =
      x.narrow(0, 2, x.size(0) - 2) - 2 * x.narrow(0, 1, x.size(0) - 2) + x.narrow(0, 0, x.size(0) - 2);
  const torch::Tensor p = a.narrow(0, 0, a.size(0) - 1) * a.narrow(0, 1, a.size(0) - 1);
  const double num = (-p).clamp_min(0).sum().item<double>(), den = p.abs().sum().item<double>();
  return den > 0 ? num / den : 0.0;
}

// Share of the energy of x [T, D] (mean removed per channel) in the period-2 component.
double nyquist_share(const torch::Tensor& x) {
  const torch::Tensor c = x - x.mean(0, true);
  const torch::Tensor sign = torch::arange(x.size(0), torch::kFloat32).remainder(2).mul(-2).add(1).unsqueeze(1);
  const torch::Tensor proj = (c * sign).sum(0);  // [D]
  const double total = c.pow(2).sum().item<double>();
  return total > 0 ? proj.pow(2).sum().item<double>() / double(x.size(0)) / total : 0.0;
}


}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string model_dir = probe_arg(argc, argv, "--model", "models/default");
    const std::string data_file = probe_arg(argc, argv, "--data", "");
    const std::string prompt = probe_arg(argc, argv, "--prompt", "walk normally");
    const int frames = probe_number(argc, argv, "--frames", 90);
    const int steps = probe_number(argc, argv, "--steps", 1000);
    const uint64_t seed = probe_number(argc, argv, "--seed", 1);
    const double guidance = probe_number(argc, argv, "--guidance", 2);
    configure_cpu_threads();
    torch::NoGradGuard no_grad;
    MotionModel model = MotionModel::load(model_dir, torch::kCPU);
    const int D = model.config.feature_dim;

    // 1. The sampling trace.
    {
      GaussianDiffusion diffusion = GaussianDiffusion::cosine(1000, steps, torch::kCPU);
      GuidedDenoiser net(model.denoiser, diffusion, guidance);
      torch::manual_seed(seed);
      DenoiserInput in{torch::randn({1, frames, D}), model.text_encoder->encode({prompt}), {}, {}, {}};
      if (model.config.past_frames > 0) {
        in.past = torch::zeros({1, model.config.past_frames, D});
        in.has_past = torch::zeros({1}, torch::kBool);
      }
      std::printf("# 1. sampling trace: '%s', %d frames, %d steps, seed %llu, guidance %g\n", prompt.c_str(), frames,
                  steps, static_cast<unsigned long long>(seed), guidance);
      std::printf("step  timestep  zigzag(x_t)  zigzag(x0_hat)  period-2 share(x0_hat)  |x0_hat| rms\n");
      const int every = std::max(1, steps / 25);
      for (int64_t t = steps - 1; t >= 0; --t) {
        const torch::Tensor x0 = net.predict_x0(in, t);
        if (t % every == 0 || t < 3)
          std::printf("%4lld  %8lld  %11.3f  %14.3f  %22.3f  %12.3f\n", static_cast<long long>(t),
                      static_cast<long long>(diffusion.model_timestep(t)), zigzag(in.x_t[0]), zigzag(x0[0]),
                      nyquist_share(x0[0]), x0.pow(2).mean().sqrt().item<double>());
        in.x_t = diffusion.sample_posterior(in.x_t, x0, t, torch::randn(in.x_t.sizes()));
      }
      std::printf("final sample: zigzag %.3f, period-2 share %.3f\n\n", zigzag(in.x_t[0]), nyquist_share(in.x_t[0]));
    }

    // 2. The frequency response around real validation clips.
    if (data_file.empty()) return 0;
    const Dataset data = load_dataset(data_file);
    std::vector<torch::Tensor> clips;
    std::vector<std::string> texts;
    std::vector<const Sample*> held_out;  // validation and test clips of 60 frames or more
    for (const Sample& s : data.clips)
      if (s.split != Split::Train && s.n_frames() >= 60) held_out.push_back(&s);
    for (size_t k = 0; k < held_out.size() && held_out.size() >= 16 && clips.size() < 16; ++k) {
      const Sample& s = *held_out[k * held_out.size() / 16];  // spread over ds1, ds2 and the extra takes
      const std::vector<float> f(s.features.begin(), s.features.begin() + 60 * D);
      clips.push_back(model.normalize(torch::tensor(f).view({60, D})));  // the model's statistics
      texts.push_back(s.segments[0].texts[0]);
    }
    check_input(clips.size() == 16, data_file, "fewer than 16 validation or test clips of 60 frames");
    const torch::Tensor x0 = torch::stack(clips);  // [B, 60, D]
    const int64_t B = x0.size(0), T = x0.size(1);
    double real_zigzag = 0;
    for (int64_t b = 0; b < B; ++b) real_zigzag += zigzag(x0[b]) / double(B);
    std::printf(
        "# real validation/test clips: zigzag of the features %.3f; largest |normalised feature| %.1f (dim %lld)\n",
        real_zigzag, x0.abs().max().item<double>(),
        static_cast<long long>(x0.abs().amax({0, 1}).argmax().item<int64_t>()));
    const torch::Tensor text = model.text_encoder->encode(texts);
    GaussianDiffusion full = GaussianDiffusion::cosine(1000, 1000, torch::kCPU);
    const std::vector<int> periods = {2, 3, 4, 6, 10, 20};
    const std::vector<int> levels = {999, 900, 750, 500, 250, 100, 50, 20, 10, 5, 1};
    std::printf(
        "# 2. denoiser gain g_P(t) for a pattern of period P frames (%lld validation/test clips of %lld frames)\n",
        static_cast<long long>(B), static_cast<long long>(T));
    std::printf("  t     ");
    for (int P : periods) std::printf("   g_P=%-2d", P);
    std::printf("   | a_P(t) per reverse step (1000-step chain):");
    for (int P : periods) std::printf(" P=%-2d  ", P);
    std::printf("\n");
    std::vector<std::vector<double>> gains(levels.size(), std::vector<double>(periods.size()));
    std::vector<double> mse_model, mse_copy;
  std::vector<std::vector<double>> group_mse;  // root height, root planar velocity, root rotation, joints
    torch::manual_seed(7);
    const torch::Tensor u = torch::randn({1, 1, D});
    for (size_t li = 0; li < levels.size(); ++li) {
      const int t = levels[li];
      const torch::Tensor steps_t = torch::full({B}, int64_t(t), torch::kInt64);
      const torch::Tensor x_t = full.q_sample(x0, steps_t, torch::randn_like(x0));
      const torch::Tensor past, has_past;  // segments without a past (X^h = empty), as segment 1 in training
      const torch::Tensor base = model.denoiser->forward(x_t, steps_t, text, past, has_past);
      const double ac = full.schedule().alphas_cumprod[size_t(t)];
      mse_model.push_back((base - x0).pow(2).mean().item<double>());
      const torch::Tensor per_feature = (base - x0).pow(2).mean(std::vector<int64_t>{0, 1});  // [D]
      group_mse.push_back({per_feature[0].item<double>(), per_feature.slice(0, 1, 3).mean().item<double>(),
                           per_feature.slice(0, 3, 9).mean().item<double>(), per_feature.slice(0, 9).mean().item<double>()});
      mse_copy.push_back((x_t / std::sqrt(ac) - x0).pow(2).mean().item<double>());
      std::printf("%4d  ", t);
      for (size_t pi = 0; pi < periods.size(); ++pi) {
        const torch::Tensor phase = torch::arange(T, torch::kFloat32) * (2 * M_PI / periods[pi]);
        const torch::Tensor c = torch::cos(phase).view({1, T, 1}) * u;  // [1, T, D]
        const double e = 0.05;
        const torch::Tensor out = model.denoiser->forward(x_t + e * c, steps_t, text, past, has_past);
        const double g = ((out - base) * c).sum().item<double>() / (e * double(B) * c.pow(2).sum().item<double>());
        gains[li][pi] = g;
        std::printf("  %7.3f", g);
      }
      std::printf("   |");
      const Schedule& s = full.schedule();
      for (size_t pi = 0; pi < periods.size(); ++pi)
        std::printf(" %6.3f", s.posterior_mean_coef1[size_t(t)] * gains[li][pi] + s.posterior_mean_coef2[size_t(t)]);
      std::printf("\n");
    }
    std::printf("\nx0 MSE at each level: the model's x0_hat, and x_t / sqrt(abar_t) (copying the input):\n");
    for (size_t li = 0; li < levels.size(); ++li)
      std::printf("  t = %3d: model %.4f, copy %.4f  (model by part: root height %.4f, root velocity %.4f, "
                  "root rotation %.4f, joints %.4f)\n",
                  levels[li], mse_model[li], mse_copy[li], group_mse[li][0], group_mse[li][1], group_mse[li][2],
                  group_mse[li][3]);
    // log of the product of a_P over the 1000-step chain, gains interpolated between the levels.
    std::printf(
        "\nlog10 of the growth of a period-P pattern over the whole 1000-step chain (0 = kept, < 0 = removed):\n");
    const Schedule& s = full.schedule();
    for (size_t pi = 0; pi < periods.size(); ++pi) {
      double log_growth = 0;
      for (int t = 999; t >= 1; --t) {
        size_t k = 0;
        while (k + 1 < levels.size() && levels[k + 1] >= t) ++k;
        double g = gains[k][pi];
        if (k + 1 < levels.size()) {
          const double w = double(levels[k] - t) / double(levels[k] - levels[k + 1]);
          g = (1 - w) * gains[k][pi] + w * gains[k + 1][pi];
        }
        log_growth += std::log10(std::abs(s.posterior_mean_coef1[size_t(t)] * g + s.posterior_mean_coef2[size_t(t)]));
      }
      std::printf("  P = %2d: %+.2f\n", periods[pi], log_growth);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pcmdm_flicker_probe: %s\n", e.what());
    return 1;
  }
}
