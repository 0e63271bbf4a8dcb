// pcmdm generate: a stream of prompts -> joints.npy, features.npy, motion.bvh, segments.json.
#include <torch/torch.h>

#include <cstdio>

#include "cli/command.h"
#include "cli/device.h"
#include "render/render.h"
#include "sampling/stream_generator.h"
#include "cli/cpu_threads.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/interrupt.h"
#include "util/progress.h"

namespace pcmdm::cli {
namespace {

struct GenerateArgs {
  std::string model, prompts_file, out, device = "cpu";
  std::vector<std::string> prompts;
  // 20 respaced steps by default: on the shipped model they scored better than 50, 100 and the
  // full 1000-step chain on FID, R-precision and Transition Distance (docs/PERFORMANCE.md).
  GenerationOptions options = [] {
    GenerationOptions o;
    o.steps = 20;
    return o;
  }();
  bool render = false, quiet = false;
};

void run_generate(const GenerateArgs& a) {
  std::vector<Prompt> prompts;
  check_input(a.prompts.empty() != a.prompts_file.empty(), "generate",
              "give the stream either as --prompt \"text:seconds\" (repeatable) or as --prompts FILE.json");
  for (const auto& p : a.prompts) prompts.push_back(parse_prompt_argument(p));
  if (!a.prompts_file.empty()) prompts = parse_prompts_json(read_file(a.prompts_file), a.prompts_file);

  configure_cpu_threads();  // one owner for the cores (train/cpu_threads.h), as every other command
  const torch::Device device = parse_device(a.device);
  MotionModel model = MotionModel::load(a.model, device);
  install_interrupt_handler();
  GenerationOptions options = a.options;
  options.on_notice = [](const std::string& notice) { std::fprintf(stderr, "%s\n", notice.c_str()); };
  Progress progress("generate (" + options.sampler + ", " + std::to_string(options.steps) + " steps)", 1000, !a.quiet);
  options.sampler_options.on_step = [&](int done, int total) {
    if (interrupted()) fail_input("generate", "interrupted; nothing was written");
    progress.update(done * int64_t(1000) / total);
  };
  GeneratedMotion g = generate_stream(model, prompts, options);
  progress.finish();
  write_generation(a.out, g, options);
  if (a.render) render_generation_outputs(a.out);
  if (!a.quiet) {
    std::printf("wrote %s: %d frames (%.1f s at %.0f fps), %zu segments, %d joints\n", a.out.c_str(), g.motion.n_frames,
                g.motion.n_frames / g.fps, g.fps, g.prompts.size(), g.motion.n_joints);
  }
}

void setup(CLI::App& app) {
  auto a = std::make_shared<GenerateArgs>();
  auto* sub = app.add_subcommand("generate", "Generate one long motion from a stream of prompts");
  sub->add_option("--model", a->model, "Model folder (model.json + model.safetensors) or checkpoint")->required();
  sub->add_option("--prompt", a->prompts,
                  "A prompt and its length, \"walk forward:3\" (repeatable, in order); longer than the model's "
                  "trained segments (up to 3600 s) is generated as consecutive windows of the same text");
  sub->add_option("--prompts", a->prompts_file, "JSON file: [{\"text\": \"walk forward\", \"seconds\": 3}, ...]");
  sub->add_option("--sampler", a->options.sampler, joined_names(sampler_catalogue(), "|"))->capture_default_str();
  sub->add_option("--steps", a->options.steps,
                  "Diffusion steps: 1000 (the full chain) or fewer (respaced; 20 scored best on the shipped model, "
                  "docs/PERFORMANCE.md)")
      ->capture_default_str();
  sub->add_flag("--ddim", a->options.ddim, "DDIM steps on the respaced chain instead of ancestral sampling");
  sub->add_option("--guidance", a->options.guidance_scale, "Classifier-free guidance scale s (Eq. 5)")
      ->capture_default_str();
  sub->add_option("--transition-frames", a->options.sampler_options.transition_frames,
                  "L_Tr, frames shared by adjacent windows (compositional)")
      ->capture_default_str();
  sub->add_option("--inpaint-frames", a->options.sampler_options.inpaint_frames,
                  "k, frames inpainted from the previous segment (inpainting)")
      ->capture_default_str();
  sub->add_flag("--sequential-windows", a->options.sampler_options.sequential_windows,
                "Compositional + PCMDM: each window sees this step's prediction of the previous one "
                "(the authors' order; N forward calls per step instead of one)");
  sub->add_flag("--strict-words", a->options.strict_words,
                "Refuse every word the model's built-in text encoder has not learned, instead of reading it "
                "through WordNet as the closest word it knows ('stroll' as 'walk')");
  sub->add_option("--seed", a->options.seed, "Random seed")->capture_default_str();
  sub->add_option("--device", a->device, "cpu or cuda")->capture_default_str();
  sub->add_option("--out", a->out, "Output folder")->required();
  sub->add_flag("--render", a->render,
                "Also write motion.png (overview + frame strip), motion.gif, and motion.mp4 when ffmpeg is installed");
  sub->add_flag("--quiet", a->quiet, "No progress output");
  sub->callback([a] { run_generate(*a); });
}

}  // namespace

PCMDM_REGISTER_COMMAND(setup, 30);

}  // namespace pcmdm::cli
