#include "render/render_motion.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "render/gif_file.h"
#include "render/png_file.h"
#include "render/video_file.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm::render {

static void make_parent_dir(const std::string& path) {
  auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) make_directories(parent.string());
}

void write_still_png(const std::string& path, const RenderInput& in, const RenderOptions& opt) {
  Image img = render_still(in, opt);
  make_parent_dir(path);
  write_png(path, img);
}

void write_gif(const std::string& path, const RenderInput& in, const RenderOptions& opt) {
  in.validate("render");
  const int step =
      opt.gif_frame_step > 0 ? opt.gif_frame_step : default_gif_frame_step(in.fps) * (camera_follows(in) ? 2 : 1);
  Animation anim(in, opt, opt.gif_size, step);
  // One palette for all frames, from up to 8 frames spread over the motion.
  std::vector<Image> samples;
  const int n = anim.n_frames(), k = std::min(n, 8);
  for (int s = 0; s < k; ++s) samples.push_back(anim.frame(k > 1 ? s * (n - 1) / (k - 1) : 0));
  GifWriter gif(opt.gif_size, opt.gif_size, Palette::median_cut(samples, 255));
  samples.clear();
  const auto delays = anim.gif_delays();
  for (int i = 0; i < n; ++i) gif.add_frame(anim.frame(i), delays[i]);
  make_parent_dir(path);
  write_file_atomic(path, gif.finish());
}

void write_mp4(const std::string& path, const RenderInput& in, const RenderOptions& opt) {
  const int size = std::max(2, opt.video_size / 2 * 2);
  Animation anim(in, opt, size, 1);
  make_parent_dir(path);
  Mp4Writer video(path, size, size, anim.fps());
  for (int i = 0; i < anim.n_frames(); ++i) video.add_frame(anim.frame(i));
  video.finish();
}

void render_to_file(const std::string& path, const RenderInput& in, const RenderOptions& opt) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".png") return write_still_png(path, in, opt);
  if (ext == ".gif") return write_gif(path, in, opt);
  if (ext == ".mp4") return write_mp4(path, in, opt);
  fail_input(path, "unknown output format '" + ext + "' (use .png, .gif or .mp4)");
}

RenderReport render_outputs(const std::string& out_dir, const RenderInput& in, const RenderOptions& opt,
                            const std::string& base_name) {
  in.validate(out_dir);
  RenderReport report;
  const std::string base = (std::filesystem::path(out_dir) / base_name).string();
  write_still_png(base + ".png", in, opt);
  report.written.push_back(base + ".png");
  write_gif(base + ".gif", in, opt);
  report.written.push_back(base + ".gif");
  if (!opt.write_mp4) return report;
  if (ffmpeg_available()) {
    write_mp4(base + ".mp4", in, opt);
    report.written.push_back(base + ".mp4");
  } else {
    report.note = base_name + ".mp4 not written: it needs the ffmpeg program on PATH (apt-get install ffmpeg)";
  }
  return report;
}

}  // namespace pcmdm::render
