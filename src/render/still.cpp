// motion.png: the overview of the whole stream above a strip of evenly sampled frames.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/motion_view.h"
#include "render/render_motion.h"
#include "render/scene.h"
#include "render/text.h"

namespace pcmdm::render {
namespace {

const Color kInk = hex_color(0x2b2f36), kMuted = hex_color(0x6b7280), kPaper = hex_color(0xffffff);

std::string seconds_label(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

std::string segment_text(const RenderInput& in, int seg) {
  if (in.segments.empty()) return "motion";
  const std::string& t = in.segments[seg].text;
  return t.empty() ? "(no text)" : t;
}

std::vector<SegmentLabel> segments_or_whole(const RenderInput& in) {
  if (!in.segments.empty()) return in.segments;
  return {{"motion", 0, in.n_frames}};
}

// Legend rows: a colour swatch, the prompt and its time span; two columns past 5 segments.
int legend_height(const RenderInput& in, bool labels) {
  if (!labels) return 0;
  const int n = int(segments_or_whole(in).size()), cols = n > 5 ? 2 : 1;
  const int rows = (n + cols - 1) / cols;
  return 14 + rows * int(line_height(15) + 4) + (in.caption.empty() ? 0 : int(line_height(13))) + 8;
}

void draw_legend(Image& img, const RenderInput& in) {
  const auto segs = segments_or_whole(in);
  const int n = int(segs.size()), cols = n > 5 ? 2 : 1, rows = (n + cols - 1) / cols;
  const int col_w = img.width / cols, row_h = int(line_height(15) + 4);
  for (int i = 0; i < n; ++i) {
    const int x = 16 + (i / rows) * col_w, y = 14 + (i % rows) * row_h;
    const Color c = segment_color(i);
    fill_rect(img, x, y + 3, x + 14, y + 17, c);
    std::string span = seconds_label(segs[i].first_frame / in.fps) + " - " +
                       seconds_label((segs[i].first_frame + segs[i].n_frames) / in.fps);
    double span_w = text_width(span, 13);
    double text_room = col_w - 40 - span_w - 14;
    double w = draw_text(img, x + 22, y, fit_text(std::to_string(i + 1) + ". " + segment_text(in, i), 15, text_room),
                         15, mix(c, kInk, 0.35f), true);
    draw_text(img, x + 22 + w + 10, y + 1, span, 13, kMuted);
  }
  if (!in.caption.empty()) draw_text(img, 16, 14 + rows * row_h, in.caption, 13, kMuted);
}

// Frames drawn in the overview: about one pose per 0.45 m of path (4..16 in all), plus the first
// frame and the last frame of every segment.
std::vector<int> overview_frames(const RenderInput& in, const MotionView& view) {
  double path = 0;
  for (size_t i = 1; i < view.root_path.size(); ++i)
    path +=
        std::hypot(view.root_path[i][0] - view.root_path[i - 1][0], view.root_path[i][2] - view.root_path[i - 1][2]);
  const int n = std::clamp(int(std::lround(path / 0.45)) + 3, 4, 16);
  const int k = std::max(1, in.n_frames / n);
  std::vector<int> frames;
  for (int t = 0; t < in.n_frames; t += k) frames.push_back(t);
  for (const auto& s : segments_or_whole(in))
    if (s.n_frames > 0) frames.push_back(s.first_frame + s.n_frames - 1);
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

std::vector<Color> path_colors(const RenderInput& in) {
  std::vector<Color> c(in.n_frames);
  for (int t = 0; t < in.n_frames; ++t) c[t] = segment_color(in.segment_of(t));
  return c;
}

GroundRegion ground_around(const MotionView& view, const std::vector<P3>& pts, double extra) {
  double lo_x = 1e18, hi_x = -1e18, lo_z = 1e18, hi_z = -1e18;
  for (const P3& p : pts)
    lo_x = std::min(lo_x, p[0]), hi_x = std::max(hi_x, p[0]), lo_z = std::min(lo_z, p[2]), hi_z = std::max(hi_z, p[2]);
  GroundRegion g;
  g.height = view.floor;
  g.centre_x = (lo_x + hi_x) / 2, g.centre_z = (lo_z + hi_z) / 2;
  g.radius = std::hypot(hi_x - lo_x, hi_z - lo_z) / 2 + extra;
  return g;
}

}  // namespace

Image render_overview(const RenderInput& in, const RenderOptions& opt) {
  in.validate("render");
  const MotionView view = make_motion_view(in, 24.0);
  const SceneStyle style;
  std::vector<int> all(in.n_frames);
  for (int t = 0; t < in.n_frames; ++t) all[t] = t;
  const int w = opt.image_width, margin = 24;
  CameraTrack track = plan_cameras(in, view, all, false, 0, 0, 0, w, w, margin);
  const int scene_h = std::clamp(int(std::lround((w - 2 * margin) * track.content_aspect)) + 2 * margin, 320, 760);
  track = plan_cameras(in, view, all, false, 0, 0, 0, w, scene_h, margin);
  const Camera& cam = track.cameras[0];

  Image scene(w, scene_h);
  draw_sky(scene, style);
  if (opt.ground) {
    draw_ground(scene, cam, ground_around(view, view.root_path, 1.5), style);
    draw_ground_path(scene, cam, view.root_path, view.floor, path_colors(in), 3.0);
  }
  const auto frames = overview_frames(in, view);
  const auto segs = segments_or_whole(in);
  for (int t : frames) {
    const int seg = in.segment_of(t);
    const SegmentLabel& s = segs[std::min<size_t>(seg, segs.size() - 1)];
    const double progress = s.n_frames > 1 ? double(t - s.first_frame) / (s.n_frames - 1) : 1.0;
    FigureStyle fig;
    fig.bone_radius = 0.016, fig.joint_radius = 0.02, fig.head_radius = 0.07;
    fig.color = mix(segment_color(seg), kPaper, float(0.62 * (1 - std::clamp(progress, 0.0, 1.0))));
    if (opt.ground) draw_contact_shadow(scene, cam, in.joint(t, 0), view.floor, 0.3, 0.12f);
    draw_figure(scene, cam, frame_joints(in, t), view.skeleton, fig);
  }
  const int legend_h = legend_height(in, opt.labels);
  Image img(w, legend_h + scene_h, kPaper);
  paste(img, scene, 0, legend_h);
  if (opt.labels) draw_legend(img, in);
  return img;
}

Image render_strip(const RenderInput& in, const RenderOptions& opt) {
  in.validate("render");
  const int n = std::min(opt.strip_panels, in.n_frames);
  if (n <= 0) return Image();
  const MotionView view = make_motion_view(in, 18.0);
  const SceneStyle style;
  const int cols = std::min(std::max(opt.strip_columns, 1), n), rows = (n + cols - 1) / cols;
  const int pw = opt.image_width / cols, ph = int(std::lround(pw * 1.25));
  const int top = opt.labels ? 24 : 4, bottom = opt.labels ? int(2 * line_height(13)) + 10 : 4;
  std::vector<int> frames(n);
  for (int i = 0; i < n; ++i) frames[i] = n > 1 ? int(std::lround(double(i) * (in.n_frames - 1) / (n - 1))) : 0;
  const CameraTrack track = plan_cameras(in, view, frames, true, 0, 0, top, pw, ph - bottom, 8);

  Image img(opt.image_width, rows * ph, kPaper);
  Image sky(pw, ph);
  draw_sky(sky, style);
  const FloorView floor(track.cameras[0], view.floor, pw, ph, style);  // panels differ by a move only
  for (int i = 0; i < n; ++i) {
    const int t = frames[i], seg = in.segment_of(t);
    const Color c = segment_color(seg);
    const Camera& cam = track.cameras[i];
    Image panel = sky;
    if (opt.ground) {
      floor.draw(panel, cam, {view.floor, track.targets[i][0], track.targets[i][2], 1.8});
      draw_contact_shadow(panel, cam, in.joint(t, 0), view.floor, 0.3, 0.2f);
    }
    FigureStyle fig;
    fig.color = c;
    draw_figure(panel, cam, frame_joints(in, t), view.skeleton, fig);
    if (opt.labels) {
      fill_rect(panel, 0, 0, pw, 4, c);
      draw_text(panel, 8, 7, seconds_label(t / in.fps), 12, kMuted);
      fill_rect(panel, 0, ph - bottom, pw, ph, kPaper, 0.75f);
      auto lines = wrap_text(segment_text(in, seg), 13, pw - 16, 2);
      for (size_t l = 0; l < lines.size(); ++l)
        draw_text(panel, 8, ph - bottom + 5 + l * line_height(13), lines[l], 13, mix(c, kInk, 0.3f));
    }
    paste(img, panel, (i % cols) * pw, (i / cols) * ph);
    // 1-pixel white gutters between panels.
    fill_rect(img, (i % cols) * pw + pw - 1, (i / cols) * ph, (i % cols) * pw + pw, (i / cols) * ph + ph, kPaper);
    fill_rect(img, (i % cols) * pw, (i / cols) * ph + ph - 1, (i % cols) * pw + pw, (i / cols) * ph + ph, kPaper);
  }
  return img;
}

Image render_still(const RenderInput& in, const RenderOptions& opt) {
  Image top = render_overview(in, opt);
  if (opt.strip_panels <= 0) return top;
  Image strip = render_strip(in, opt);
  const int gap = 6;
  Image img(top.width, top.height + gap + strip.height, kPaper);
  paste(img, top, 0, 0);
  paste(img, strip, 0, top.height + gap);
  return img;
}

}  // namespace pcmdm::render
