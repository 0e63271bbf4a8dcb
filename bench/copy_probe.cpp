// Can the denoiser learn to use x_t at all? (docs/QUALITY.md, "Session 16")
// Trains a fresh denoiser on the train split's segments at ONE fixed noise level t, without text
// or past, and logs its x0 MSE on the same fixed held-out batch against the two references: the
// data's own mean (the normalised features' variance, about 1) and copying x_t / sqrt(abar_t).
// At a fixed t nothing has to tell the network how far to trust x_t, so what is left is whether
// the architecture passes a frame's own input to its output.
// First it prints how far the normalised training features reach: the six features with the largest
// |x| (and their std), the root's and the rotations' deviations, and the spread of a row's mean x^2.
//
// With --t-max above --t, training draws each row's t uniformly from t..t-max (the full objective's
// mixture of noise levels when t-max is 999) while the held-out error is still read at t alone.
//
//   pcmdm_copy_probe --data FILE.pcd [--t 10] [--t-max T] [--steps 600] [--latent 128] [--layers 4] [--ff 512]
//                    [--pre-ln 0] (pre_ln) [--dropout 0.1] [--lr 4e-4] [--batch 32] [--seed 1] [--std-floor 0]
//                    [--filter 0] (learned_filter_taps) [--correction 0] (correction_net_width)
//                    [--correction-sd 0.22] [--correction-frames 5]
#include <torch/torch.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include "probe_args.h"
#include "cli/cpu_threads.h"
#include "data/dataset_file.h"
#include "diffusion/gaussian_diffusion.h"
#include "model/denoiser.h"
#include "train/training_objective.h"
#include "train/training_set.h"
#include "util/error.h"

using namespace pcmdm;

int main(int argc, char** argv) {
  try {
    const std::string data_file = probe_arg(argc, argv, "--data", "");
    check_input(!data_file.empty(), "--data", "a prepared FILE.pcd is required");
    const int64_t level = probe_number(argc, argv, "--t", 10);
    const int steps = probe_number(argc, argv, "--steps", 600);
    const int batch_size = probe_number(argc, argv, "--batch", 32);
    const double lr = probe_number(argc, argv, "--lr", 4e-4);
    const uint64_t seed = probe_number(argc, argv, "--seed", 1);
    const int64_t level_max = probe_number(argc, argv, "--t-max", double(level));
    check_input(level >= 0 && level < 1000, "--t", "must be in 0..999");
    check_input(level_max >= level && level_max < 1000, "--t-max", "must be in t..999");
    check_input(steps > 0 && batch_size > 0 && lr > 0, "--steps, --batch, --lr", "must be positive");
    configure_cpu_threads();

    Dataset data = load_dataset(data_file);
    const double std_floor = probe_number(argc, argv, "--std-floor", 0);
    for (float& sd : data.std) sd = std::max(sd, float(std_floor));
    TrainingSet train(data, SampleSource::Clips, seed);
    TrainingSet held_out(data, SampleSource::Clips, seed, Split::Val);
    {  // the normalised features' range over one pass of the train split
      TrainRng scan(seed);
      torch::Tensor max_abs = torch::zeros({train.dim()});
      std::vector<double> row_ms;
      for (int64_t s = 0; s < train.epoch_size() / 64; ++s) {
        const SegmentBatch b = train.batch(s, 64, scan).first;
        const torch::Tensor m = b.mask.unsqueeze(-1).to(torch::kFloat32), x = b.x0 * m;
        max_abs = torch::maximum(max_abs, x.abs().amax({0, 1}));
        const torch::Tensor r =
            x.pow(2).sum(std::vector<int64_t>{1, 2}) / (m.sum(std::vector<int64_t>{1, 2}) * train.dim());
        for (int64_t i = 0; i < r.size(0); ++i) row_ms.push_back(r[i].item<double>());
      }
      const torch::Tensor order = std::get<1>(max_abs.sort(0, true));
      for (int k = 0; k < 6; ++k) {
        const int64_t d = order[k].item<int64_t>();
        const int64_t joint =
            d < 3 ? -1 : (d - 3) / 6;  // motion/features.h: root height, planar velocity, 6D per joint
        const std::string name = joint < 0 ? "root" : data.skeleton.names.at(size_t(joint));
        std::printf("feature %lld (%s): std %.5f, max |x| %.1f\n", (long long)d, name.c_str(), data.std[size_t(d)],
                    max_abs[d].item<double>());
      }
      std::vector<float> rotation_std(data.std.begin() + 3, data.std.end());
      std::sort(rotation_std.begin(), rotation_std.end());
      const auto below = std::lower_bound(rotation_std.begin(), rotation_std.end(), 0.0035f) - rotation_std.begin();
      std::printf("root std %.4f %.4f %.4f; rotation features: %td of %zu below 0.0035, smallest %.5f, median %.3f\n",
                  data.std[0], data.std[1], data.std[2], below, rotation_std.size(), rotation_std.front(),
                  rotation_std[rotation_std.size() / 2]);
      std::sort(row_ms.begin(), row_ms.end());
      const size_t n = row_ms.size();
      std::printf("a row's mean x^2: median %.2f, p99 %.2f, p99.9 %.2f, max %.2f (%zu rows)\n", row_ms[n / 2],
                  row_ms[n * 99 / 100], row_ms[n * 999 / 1000], row_ms[n - 1], n);
    }
    DenoiserConfig c;
    c.feature_dim = train.dim();
    c.latent_dim = probe_number(argc, argv, "--latent", 128);
    c.num_layers = probe_number(argc, argv, "--layers", 4);
    c.ff_dim = probe_number(argc, argv, "--ff", 512);
    c.num_heads = 4;
    c.dropout = probe_number(argc, argv, "--dropout", 0.1);
    c.pre_ln = probe_number(argc, argv, "--pre-ln", 0) != 0;
    c.past_frames = 0;
    c.text_dim = 8;
    c.learned_filter_taps = probe_number(argc, argv, "--filter", 0);
    c.correction_net_width = probe_number(argc, argv, "--correction", 0);
    c.correction_net_data_std = probe_number(argc, argv, "--correction-sd", 0.22);
    c.correction_net_frames = probe_number(argc, argv, "--correction-frames", 5);
    c.validate("pcmdm_copy_probe");
    torch::manual_seed(seed);
    Denoiser net(c);
    torch::optim::AdamW opt(net->parameters(), torch::optim::AdamWOptions(lr).weight_decay(0.0));
    const GaussianDiffusion diffusion = GaussianDiffusion::cosine(1000, 1000, torch::kCPU);
    const double abar = diffusion.schedule().alphas_cumprod[size_t(level)];

    TrainRng rng(seed);
    const TrainBatch fixed = held_out.batch(0, 64, rng);
    const SegmentBatch& v = fixed.first;
    torch::manual_seed(seed + 1);
    const torch::Tensor v_noise = torch::randn_like(v.x0);
    const torch::Tensor v_t = torch::full({v.rows()}, level, torch::kInt64);
    const torch::Tensor v_xt = diffusion.q_sample(v.x0, v_t, v_noise);
    const double copy_mse = masked_mse(v_xt / std::sqrt(abar), v.x0, v.mask).item<double>();
    const double mean_mse = masked_mse(torch::zeros_like(v.x0), v.x0, v.mask).item<double>();
    std::printf("t = %lld: held-out x0 MSE of the data mean %.4f, of copying x_t %.6f\n", (long long)level, mean_mse,
                copy_mse);
    std::printf("step,train_mse,held_out_mse\n");
    for (int step = 0; step < steps; ++step) {
      net->train();
      const SegmentBatch b = train.batch(step, batch_size, rng).first;
      std::vector<int64_t> levels;
      for (int64_t i = 0; i < b.rows(); ++i)  // no draw at a fixed t, so its data order stays session 16's
        levels.push_back(level_max == level ? level : level + int64_t(rng.below(uint64_t(level_max - level + 1))));
      const torch::Tensor t = torch::tensor(levels, torch::kInt64);
      const torch::Tensor x_t = diffusion.q_sample(b.x0, t, torch::randn_like(b.x0));
      const torch::Tensor loss =
          masked_mse(net->forward(x_t, t, torch::zeros({b.rows(), c.text_dim}), {}, {}, b.mask), b.x0, b.mask);
      opt.zero_grad();
      loss.backward();
      torch::nn::utils::clip_grad_norm_(net->parameters(), 1.0);
      opt.step();
      if ((step + 1) % 50 == 0 || step == 0) {
        torch::NoGradGuard no_grad;
        net->eval();
        const double held =
            masked_mse(net->forward(v_xt, v_t, torch::zeros({v.rows(), c.text_dim}), {}, {}, v.mask), v.x0, v.mask)
                .item<double>();
        std::printf("%d,%.5f,%.5f\n", step + 1, loss.item<double>(), held);
        std::fflush(stdout);
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pcmdm_copy_probe: %s\n", e.what());
    return 1;
  }
}
