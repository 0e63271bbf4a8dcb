// motion.gif / motion.mp4: one picture per shown frame, camera planned once for the whole motion.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/gif_file.h"
#include "render/motion_view.h"
#include "render/render_motion.h"
#include "render/scene.h"
#include "render/text.h"

namespace pcmdm::render {

namespace {
const Color kInk = hex_color(0x2b2f36), kMuted = hex_color(0x5b6370), kPaper = hex_color(0xffffff);
}

struct Animation::Plan {
  RenderInput in;
  RenderOptions opt;
  MotionView view;
  SceneStyle style;
  int size = 320, step = 1;
  bool follow = false;
  std::vector<int> frames;  // source frame of each shown frame
  CameraTrack track;
  Image sky;
  std::unique_ptr<FloorView> floor;  // the cameras only move along the ground: rays cast once
  Image fixed_background;            // sky + ground when the camera does not move
  std::vector<Color> path_colors;

  GroundRegion ground(int i) const {
    if (follow) return {view.floor, track.targets[i][0], track.targets[i][2], 2.2};
    double lo_x = 1e18, hi_x = -1e18, lo_z = 1e18, hi_z = -1e18;
    for (const P3& p : view.root_path)
      lo_x = std::min(lo_x, p[0]), hi_x = std::max(hi_x, p[0]), lo_z = std::min(lo_z, p[2]),
      hi_z = std::max(hi_z, p[2]);
    return {view.floor, (lo_x + hi_x) / 2, (lo_z + hi_z) / 2, std::hypot(hi_x - lo_x, hi_z - lo_z) / 2 + 1.8};
  }
  Image background(int i) const {
    Image img = sky;
    if (floor) floor->draw(img, track.cameras[i], ground(i));
    return img;
  }
};

int default_gif_frame_step(double fps) { return std::max(1, int(std::ceil(fps / 30.0 - 1e-9))); }

bool camera_follows(const RenderInput& in) { return path_is_long(make_motion_view(in)); }

Animation::Animation(const RenderInput& in, const RenderOptions& opt, int size, int frame_step) {
  in.validate("render");
  auto p = std::make_unique<Plan>();
  p->in = in;
  p->opt = opt;
  p->size = size;
  p->step = std::max(1, frame_step);
  p->view = make_motion_view(in, 20.0);
  p->follow = path_is_long(p->view);
  for (int t = 0; t < in.n_frames; t += p->step) p->frames.push_back(t);
  const double top = opt.labels ? 30 : 0, bottom = opt.labels ? 30 : 0;
  p->track = plan_cameras(in, p->view, p->frames, p->follow, 2.0, 0, top, size, size - bottom, 8);
  p->sky = Image(size, size);
  draw_sky(p->sky, p->style);
  if (opt.ground) p->floor = std::make_unique<FloorView>(p->track.cameras[0], p->view.floor, size, size, p->style);
  if (!p->follow) p->fixed_background = p->background(0);
  for (int t = 0; t < in.n_frames; ++t)
    p->path_colors.push_back(mix(segment_color(in.segment_of(t)), p->style.ground, 0.5f));
  plan_ = std::move(p);
}

Animation::~Animation() = default;

int Animation::n_frames() const { return int(plan_->frames.size()); }
int Animation::source_frame(int i) const { return plan_->frames[i]; }
const Camera& Animation::camera(int i) const { return plan_->track.cameras[i]; }
double Animation::fps() const { return plan_->in.fps / plan_->step; }
std::vector<int> Animation::gif_delays() const { return render::gif_delays(n_frames(), plan_->in.fps, plan_->step); }

// The prompt on top, a frame counter and a timeline of the segments (with a cursor) below.
static void draw_overlay(Image& img, const RenderInput& in, int t) {
  const int seg = in.segment_of(t), w = img.width, h = img.height;
  const Color c = segment_color(seg);
  std::string prompt = in.segments.empty() ? "" : in.segments[seg].text;
  fill_rect(img, 0, 0, w, 28, kPaper, 0.7f);
  if (!prompt.empty()) {
    draw_text(img, 8, 5, fit_text(std::to_string(seg + 1) + ". " + prompt, 15, w - 16, true), 15, mix(c, kInk, 0.3f),
              true);
  }
  char counter[64];
  std::snprintf(counter, sizeof counter, "frame %d / %d    %.2f s", t + 1, in.n_frames, t / in.fps);
  fill_rect(img, 0, h - 28, w, h, kPaper, 0.7f);
  draw_text(img, w - 8 - text_width(counter, 11), h - 27, counter, 11, kMuted);
  // Timeline: each segment's share of the stream in its colour, the current frame marked.
  const int x0 = 8, x1 = w - 8, y0 = h - 10, y1 = h - 5;
  auto x_of = [&](double frame) { return x0 + (x1 - x0) * frame / in.n_frames; };
  if (in.segments.empty()) {
    fill_rect(img, x0, y0, x1, y1, segment_color(0));
  } else {
    for (size_t i = 0; i < in.segments.size(); ++i) {
      const auto& s = in.segments[i];
      fill_rect(img, int(std::lround(x_of(s.first_frame))), y0, int(std::lround(x_of(s.first_frame + s.n_frames))), y1,
                mix(segment_color(int(i)), kPaper, int(i) == seg ? 0.f : 0.45f));
    }
  }
  const double cx = x_of(t + 0.5);
  draw_line(img, {cx, double(y0 - 3)}, {cx, double(y1 + 2)}, 2.5, kInk);
}

Image Animation::frame(int i) const {
  const Plan& p = *plan_;
  const int t = p.frames[i];
  const Camera& cam = p.track.cameras[i];
  Image img = p.follow ? p.background(i) : p.fixed_background;
  if (p.opt.ground) {
    draw_ground_path(img, cam, p.view.root_path, p.view.floor, p.path_colors, 2.0);
    draw_contact_shadow(img, cam, p.in.joint(t, 0), p.view.floor, 0.32, 0.22f);
  }
  FigureStyle fig;
  fig.color = segment_color(p.in.segment_of(t));
  draw_figure(img, cam, frame_joints(p.in, t), p.view.skeleton, fig);
  if (p.opt.labels) draw_overlay(img, p.in, t);
  return img;
}

}  // namespace pcmdm::render
