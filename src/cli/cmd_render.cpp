// pcmdm render: pictures of a generated stream (an OUT_DIR or a joints.npy).
#include <cstdio>
#include <memory>

#include "cli/command.h"
#include "render/render.h"

namespace pcmdm::cli {
namespace {

struct RenderArgs {
  std::string input, out;
  render::RenderOptions options;
  bool no_mp4 = false;
};

void run_render(const RenderArgs& a) {
  render::RenderInput in = render::load_render_input(a.input);
  render::RenderOptions opt = a.options;
  opt.write_mp4 = !a.no_mp4;
  if (!a.out.empty()) {
    render::render_to_file(a.out, in, opt);
    std::printf("wrote %s\n", a.out.c_str());
    return;
  }
  render::RenderReport r = render::render_outputs(render::default_output_dir(a.input), in, opt);
  for (const auto& p : r.written) std::printf("wrote %s\n", p.c_str());
  if (!r.note.empty()) std::fprintf(stderr, "note: %s\n", r.note.c_str());
}

void setup(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  auto* sub = app.add_subcommand(
      "render", "Draw a generated motion: motion.png (overview + frame strip), motion.gif, motion.mp4 (with ffmpeg)");
  sub->add_option("input", a->input, "An OUT_DIR of 'pcmdm generate' or a joints.npy (T x J x 3, metres, Y-up)")
      ->required();
  sub->add_option("--out", a->out, "Write one file instead; its extension picks the format: .png, .gif or .mp4");
  sub->add_option("--width", a->options.image_width, "Width of motion.png in pixels")
      ->check(CLI::Range(200, 8000))
      ->capture_default_str();
  sub->add_option("--panels", a->options.strip_panels, "Frames in motion.png's strip (0: none)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  sub->add_option("--gif-size", a->options.gif_size, "motion.gif is N x N pixels")
      ->check(CLI::Range(32, 2048))
      ->capture_default_str();
  sub->add_option("--gif-step", a->options.gif_frame_step, "Show every Nth frame in the GIF (0: auto, <= 30 fps)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  sub->add_option("--video-size", a->options.video_size, "motion.mp4 is N x N pixels (even)")
      ->check(CLI::Range(32, 4096))
      ->capture_default_str();
  sub->add_flag("--no-mp4", a->no_mp4, "Do not write motion.mp4 even when ffmpeg is available");
  sub->callback([a] { run_render(*a); });
}

}  // namespace

PCMDM_REGISTER_COMMAND(setup, 50);

}  // namespace pcmdm::cli
