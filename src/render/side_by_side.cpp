#include "render/side_by_side.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "render/gif_file.h"
#include "render/png_file.h"
#include "render/video_file.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm::render {
namespace {

Image side_by_side(const Image& a, const Image& b) {
  Image out(a.width + b.width, std::max(a.height, b.height));
  paste(out, a, 0, 0);
  paste(out, b, a.width, 0);
  return out;
}

// The two animations on one clock, at the left one's shown frame rate.
struct PairedAnimation {
  Animation left, right;
  int n = 0;

  PairedAnimation(const RenderInput& l, const RenderInput& r, const RenderOptions& opt, int size, int step_l)
      : left(l, opt, size, step_l), right(r, opt, size, std::max(1, int(std::lround(step_l * r.fps / l.fps)))) {
    const double seconds = std::max(left.n_frames() / left.fps(), right.n_frames() / right.fps());
    n = std::max(1, int(std::ceil(seconds * left.fps() - 1e-9)));
  }
  Image frame(int i) const {
    const double t = i / left.fps();
    const int a = std::min(i, left.n_frames() - 1);
    const int b = std::min(int(std::lround(t * right.fps())), right.n_frames() - 1);
    return side_by_side(left.frame(a), right.frame(b));
  }
};

void make_parent_dir(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) make_directories(parent.string());
}

}  // namespace

Image render_side_by_side_still(const RenderInput& left, const RenderInput& right, const RenderOptions& opt) {
  RenderOptions half = opt;
  half.image_width = std::max(200, opt.image_width / 2);
  return side_by_side(render_still(left, half), render_still(right, half));
}

void write_side_by_side_png(const std::string& path, const RenderInput& left, const RenderInput& right,
                            const RenderOptions& opt) {
  const Image img = render_side_by_side_still(left, right, opt);
  make_parent_dir(path);
  write_png(path, img);
}

void write_side_by_side_gif(const std::string& path, const RenderInput& left, const RenderInput& right,
                            const RenderOptions& opt) {
  left.validate("render (left)");
  right.validate("render (right)");
  const int step = opt.gif_frame_step > 0
                       ? opt.gif_frame_step
                       : default_gif_frame_step(left.fps) * (camera_follows(left) || camera_follows(right) ? 2 : 1);
  const PairedAnimation anim(left, right, opt, opt.gif_size, step);
  std::vector<Image> samples;
  const int k = std::min(anim.n, 8);
  for (int s = 0; s < k; ++s) samples.push_back(anim.frame(k > 1 ? s * (anim.n - 1) / (k - 1) : 0));
  GifWriter gif(2 * opt.gif_size, opt.gif_size, Palette::median_cut(samples, 255));
  samples.clear();
  const auto delays = gif_delays(anim.n, left.fps, step);
  for (int i = 0; i < anim.n; ++i) gif.add_frame(anim.frame(i), delays[i]);
  make_parent_dir(path);
  write_file_atomic(path, gif.finish());
}

void write_side_by_side_mp4(const std::string& path, const RenderInput& left, const RenderInput& right,
                            const RenderOptions& opt) {
  const int size = std::max(2, opt.video_size / 2 * 2);
  const PairedAnimation anim(left, right, opt, size, 1);
  make_parent_dir(path);
  Mp4Writer video(path, 2 * size, size, anim.left.fps());
  for (int i = 0; i < anim.n; ++i) video.add_frame(anim.frame(i));
  video.finish();
}

void render_side_by_side_to_file(const std::string& path, const RenderInput& left, const RenderInput& right,
                                 const RenderOptions& opt) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".png") return write_side_by_side_png(path, left, right, opt);
  if (ext == ".gif") return write_side_by_side_gif(path, left, right, opt);
  if (ext == ".mp4") return write_side_by_side_mp4(path, left, right, opt);
  fail_input(path, "unknown output format '" + ext + "' (use .png, .gif or .mp4)");
}

RenderReport render_side_by_side_outputs(const std::string& out_dir, const std::string& base, const RenderInput& left,
                                         const RenderInput& right, const RenderOptions& opt) {
  RenderReport report;
  const std::string stem = (std::filesystem::path(out_dir) / base).string();
  write_side_by_side_png(stem + ".png", left, right, opt);
  report.written.push_back(stem + ".png");
  write_side_by_side_gif(stem + ".gif", left, right, opt);
  report.written.push_back(stem + ".gif");
  if (!opt.write_mp4) return report;
  if (ffmpeg_available()) {
    write_side_by_side_mp4(stem + ".mp4", left, right, opt);
    report.written.push_back(stem + ".mp4");
  } else {
    report.note = base + ".mp4 not written: it needs the ffmpeg program on PATH (apt-get install ffmpeg)";
  }
  return report;
}

}  // namespace pcmdm::render
