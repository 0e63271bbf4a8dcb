// pcmdm train-evaluator: the MotionCLIP evaluator of the paper's Sec. 5.2 on a prepared data set.
#include <torch/torch.h>

#include <cstdio>

#include "cli/command.h"
#include "cli/device.h"
#include "cli/cpu_threads.h"
#include "data/dataset_file.h"
#include "eval/evaluator_training.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_file.h"
#include "util/interrupt.h"
#include "util/progress.h"

namespace pcmdm::cli {
namespace {

struct TrainEvaluatorArgs {
  std::string data, out, device = "cpu", size = "small", config_file;
  EvaluatorTrainingOptions options;
  bool resume = false, quiet = false;
};

void print_retrieval(const nlohmann::json& r) {
  for (const char* set : {"pairs", "clips"}) {
    if (!r.contains(set)) continue;
    const auto& s = r[set];
    std::printf(
        "test retrieval (%s, %d samples, pools of 32): R@1 %.3f  R@2 %.3f  R@3 %.3f  (chance with 32 distinct texts: "
        "%.3f / %.3f)\n",
        set, s["count"].get<int>(), s["top1"].get<double>(), s["top2"].get<double>(), s["top3"].get<double>(), 1.0 / 32,
        3.0 / 32);
  }
}

void run(TrainEvaluatorArgs a) {
  configure_cpu_threads();
  a.options.device = parse_device(a.device);
  a.options.config = MotionClipConfig::preset(a.size, "--size");
  if (!a.config_file.empty()) {
    nlohmann::json j = read_json_file(a.config_file);
    if (!j.contains("preset")) j["preset"] = a.size;
    a.options.config = MotionClipConfig::from_json(j, a.config_file);
  }
  const Dataset data = load_dataset(a.data);
  if (!a.resume)
    check_input(!file_exists(a.out + "/evaluator.json"), a.out,
                "already holds an evaluator (use --resume to continue it, or another --out)");
  EvaluatorTrainer trainer(data, a.out, a.options, a.resume);
  install_interrupt_handler();
  Progress progress("train-evaluator", trainer.total_steps(), !a.quiet);
  double recent = 0;
  bool stopped = false;
  while (trainer.steps_done() < trainer.total_steps()) {
    const double loss = trainer.step();
    recent = recent == 0 ? loss : 0.98 * recent + 0.02 * loss;
    char extra[64];
    std::snprintf(extra, sizeof extra, "loss %.4f", recent);
    progress.update(trainer.steps_done(), extra);
    if (trainer.steps_done() % a.options.checkpoint_every == 0) trainer.save_checkpoint();
    if (interrupted()) {
      stopped = true;
      break;
    }
  }
  progress.finish();
  torch::manual_seed(0);
  trainer.evaluator().test_retrieval = evaluate_retrieval(trainer.evaluator(), data, data.eval_split, a.options.seed);
  trainer.save_checkpoint();
  if (stopped) {
    std::printf("interrupted at step %d; saved %s (continue with --resume)\n", trainer.steps_done(), a.out.c_str());
  } else {
    std::printf("wrote %s after %d steps (final loss %.4f)\n", a.out.c_str(), trainer.steps_done(), recent);
  }
  if (!a.quiet) print_retrieval(trainer.evaluator().test_retrieval);
}

void setup(CLI::App& app) {
  auto a = std::make_shared<TrainEvaluatorArgs>();
  auto* sub = app.add_subcommand("train-evaluator", "Train the MotionCLIP evaluator used by `pcmdm eval`");
  sub->add_option("--data", a->data, "Prepared data set (.pcd from `pcmdm prepare`)")->required();
  sub->add_option("--out", a->out, "Evaluator folder to write")->required();
  sub->add_option("--steps", a->options.steps, "Total optimisation steps")->capture_default_str();
  sub->add_option("--batch", a->options.batch, "Batch size (paper: 32)")->capture_default_str();
  sub->add_option("--lr", a->options.lr, "AdamW learning rate (paper: 1e-4)")->capture_default_str();
  sub->add_option("--size", a->size, "small (CPU default), paper (Table 5) or authors (their code)")
      ->capture_default_str();
  sub->add_option("--config", a->config_file, "JSON file overriding evaluator sizes (keys of evaluator.json's config)");
  sub->add_option("--checkpoint-every", a->options.checkpoint_every, "Save every N steps")->capture_default_str();
  sub->add_option("--seed", a->options.seed, "Random seed")->capture_default_str();
  sub->add_option("--device", a->device, "cpu or cuda")->capture_default_str();
  sub->add_flag("--resume", a->resume, "Continue the evaluator in --out up to --steps");
  sub->add_flag("--quiet", a->quiet, "No progress output");
  sub->callback([a] { run(*a); });
}

}  // namespace

PCMDM_REGISTER_COMMAND(setup, 25);

}  // namespace pcmdm::cli
