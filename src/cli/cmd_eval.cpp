// pcmdm eval: the paper's Tables 1-2 for trained models, scored by a trained MotionCLIP evaluator.
#include <torch/torch.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/command.h"
#include "cli/device.h"
#include "cli/cpu_threads.h"
#include "data/dataset_file.h"
#include "eval/protocol.h"
#include "eval/sweep.h"
#include "sampling/sampler_registry.h"
#include "util/error.h"
#include "util/interrupt.h"
#include "util/progress.h"

namespace pcmdm::cli {
namespace {

struct EvalArgs {
  std::string model, model_mdm, evaluator, data, out, samplers = "all", stream = "both", device = "cpu", sweep;
  EvalOptions options;
  bool quiet = false;
};

// "all", or a comma list of "base" (each model's own row; its sampler's name says the same) and
// the registry's "+ <name>" rows.
std::vector<std::string> parse_variants(const std::string& text) {
  if (text == "all") return {};
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string v;
  while (std::getline(in, v, ',')) {
    if (v != "base") {
      const SamplerInfo& s = find_sampler(sampler_catalogue(), v, "--samplers");
      if (s.table_row != TableRow::Plus) v = "base";
    }
    out.push_back(v);
  }
  return out;
}

void run(EvalArgs a) {
  configure_cpu_threads();
  const torch::Device device = parse_device(a.device);
  check_input(a.stream == "pairs" || a.stream == "mixed" || a.stream == "both", "--stream",
              "expected pairs, mixed or both");
  a.options.pairs_stream = a.stream != "mixed";
  a.options.mixed_stream = a.stream != "pairs";
  std::vector<std::string> variants = parse_variants(a.samplers);
  std::optional<SweepSpec> sweep;
  if (!a.sweep.empty()) {
    sweep = parse_sweep(a.sweep, "--sweep");
    variants = sweep_variants(*sweep, variants);
  }

  // Each model's kind comes from its config: past_frames = 0 is MDM, otherwise PCMDM.
  std::vector<std::unique_ptr<MotionModel>> models;
  MotionModel *mdm = nullptr, *pcmdm = nullptr;
  for (const std::string& path : {a.model, a.model_mdm}) {
    if (path.empty()) continue;
    models.push_back(std::make_unique<MotionModel>(MotionModel::load(path, device)));
    MotionModel*& slot = is_pcmdm(*models.back()) ? pcmdm : mdm;
    check_input(slot == nullptr, path,
                std::string("both models are ") + (is_pcmdm(*models.back()) ? "PCMDM" : "MDM") +
                    " models; give one MDM (past_frames 0) and one PCMDM model");
    slot = models.back().get();
  }
  const std::vector<EvalMethod> methods = paper_methods(mdm, pcmdm, variants);
  check_input(!methods.empty(), "--samplers", "selects no row");
  MotionClipEvaluator evaluator = MotionClipEvaluator::load(a.evaluator, device);
  const Dataset data = load_dataset(a.data);

  install_interrupt_handler();
  std::unique_ptr<Progress> progress;  // the total is known once the streams are drawn
  a.options.on_progress = [&](int64_t done, int64_t total, const std::string& what) {
    if (interrupted()) fail_input("eval", "interrupted; no report was written");
    if (!progress) progress = std::make_unique<Progress>("eval: streams", total, !a.quiet);
    progress->update(done, what);
  };
  if (sweep) {
    const SweepResult result = run_sweep(evaluator, data, methods, a.options, *sweep);
    if (progress) progress->finish();
    const std::vector<std::string> pngs = write_sweep(a.out, result);
    if (!a.quiet) {
      std::printf("%s\nwrote %s/sweep.md, sweep.json", sweep_markdown(result).c_str(), a.out.c_str());
      for (const std::string& png : pngs) std::printf(", %s", png.c_str());
      std::printf("\n");
    }
    return;
  }
  const EvalReport report = run_evaluation(evaluator, data, methods, a.options);
  if (progress) progress->finish();
  write_report(a.out, report);
  if (!a.quiet) std::printf("%s\nwrote %s/report.md and report.json\n", report_markdown(report).c_str(), a.out.c_str());
}

void setup(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  auto* sub = app.add_subcommand("eval", "Evaluate models as in the paper's Tables 1-2 (report.md + report.json)");
  sub->add_option("--model", a->model, "Model folder (MDM or PCMDM, told apart by past_frames)")->required();
  sub->add_option("--model-mdm", a->model_mdm,
                  "A second model folder, so MDM and PCMDM rows come from their own networks");
  sub->add_option("--evaluator", a->evaluator, "Evaluator folder from `pcmdm train-evaluator`")->required();
  sub->add_option("--data", a->data, "Prepared data set (.pcd); its evaluation split is used")->required();
  sub->add_option("--samplers", a->samplers,
                  "all, or a comma list of base (each model's own row) and " + joined_names(sampler_catalogue(), ", "))
      ->capture_default_str();
  sub->add_option("--reps", a->options.reps, "Repetitions (paper: 10)")->capture_default_str();
  sub->add_option("--samples", a->options.samples, "Streams per repetition (paper: 1000)")->capture_default_str();
  sub->add_option("--steps", a->options.steps, "Diffusion steps: 1000 or fewer (respaced)")->capture_default_str();
  sub->add_flag("--ddim", a->options.ddim, "DDIM on the respaced chain");
  sub->add_option("--guidance", a->options.guidance_scale, "Classifier-free guidance scale")->capture_default_str();
  sub->add_option("--transition-frames", a->options.sampler_options.transition_frames, "L_Tr (compositional)")
      ->capture_default_str();
  sub->add_option("--inpaint-frames", a->options.sampler_options.inpaint_frames, "k (inpainting)")
      ->capture_default_str();
  sub->add_option("--stream", a->stream, "pairs (cut from one clip), mixed (two different prompts) or both")
      ->capture_default_str();
  sub->add_option("--jerk-window", a->options.jerk_window, "Frames around each transition for Peak Jerk / AUJ")
      ->capture_default_str();
  sub->add_option("--seed", a->options.seed, "Random seed")->capture_default_str();
  sub->add_option("--sweep", a->sweep,
                  "Ablation (paper Sec. 5.5): KNOB=V1,V2,... with KNOB inpaint-frames, transition-frames or guidance; "
                  "writes sweep.md/json and one figure per stream");
  sub->add_option("--device", a->device, "cpu or cuda")->capture_default_str();
  sub->add_option("--out", a->out, "Report folder")->required();
  sub->add_flag("--quiet", a->quiet, "No progress output");
  sub->callback([a] { run(*a); });
}

}  // namespace

PCMDM_REGISTER_COMMAND(setup, 40);

}  // namespace pcmdm::cli
