// pcmdm render: pictures of a motion (an OUT_DIR, a joints.npy or any BVH file), or of two motions
// side by side.
#include <cstdio>
#include <memory>

#include "cli/command.h"
#include "render/render.h"
#include "render/side_by_side.h"
#include "util/error.h"

namespace pcmdm::cli {
namespace {

struct RenderArgs {
  std::vector<std::string> inputs;
  std::string out, out_dir;
  render::RenderOptions options;
  bool no_mp4 = false;
};

void print_report(const render::RenderReport& r) {
  for (const auto& p : r.written) std::printf("wrote %s\n", p.c_str());
  if (!r.note.empty()) std::fprintf(stderr, "note: %s\n", r.note.c_str());
}

void run_render(const RenderArgs& a) {
  check_input(a.inputs.size() == 1 || a.inputs.size() == 2, "render", "give one motion, or two to draw side by side");
  render::RenderOptions opt = a.options;
  opt.write_mp4 = !a.no_mp4;
  if (a.inputs.size() == 2) {
    const render::RenderInput left = render::load_render_input(a.inputs[0]);
    const render::RenderInput right = render::load_render_input(a.inputs[1]);
    if (!a.out.empty()) {
      render::render_side_by_side_to_file(a.out, left, right, opt);
      std::printf("wrote %s\n", a.out.c_str());
      return;
    }
    print_report(
        render::render_side_by_side_outputs(a.out_dir.empty() ? "." : a.out_dir, "side_by_side", left, right, opt));
    return;
  }
  const std::string& input = a.inputs[0];
  render::RenderInput in = render::load_render_input(input);
  if (!a.out.empty()) {
    render::render_to_file(a.out, in, opt);
    std::printf("wrote %s\n", a.out.c_str());
    return;
  }
  const std::string dir = a.out_dir.empty() ? render::default_output_dir(input) : a.out_dir;
  print_report(render::render_outputs(dir, in, opt, render::default_output_name(input)));
}

void setup(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  auto* sub =
      app.add_subcommand("render",
                         "Draw a motion: motion.png (overview + frame strip), motion.gif, motion.mp4 (with ffmpeg); "
                         "two motions are drawn side by side");
  sub->add_option("input", a->inputs,
                  "An OUT_DIR of 'pcmdm generate', a joints.npy (T x J x 3, metres, Y-up) or a .bvh file; "
                  "give two to draw them side by side (side_by_side.png, .gif, .mp4)")
      ->required()
      ->expected(1, 2);
  sub->add_option("--out", a->out, "Write one file instead; its extension picks the format: .png, .gif or .mp4");
  sub->add_option("--out-dir", a->out_dir,
                  "Folder for the pictures (default: the OUT_DIR, the joints.npy's folder, or the current "
                  "folder for a BVH file and for two motions)");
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
