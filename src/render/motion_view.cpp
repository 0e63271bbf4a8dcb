#include "render/motion_view.h"

#include <algorithm>
#include <cmath>

namespace pcmdm::render {

static constexpr double kPi = 3.14159265358979323846;

std::vector<P3> frame_joints(const RenderInput& in, int frame) {
  std::vector<P3> j(in.n_joints);
  for (int k = 0; k < in.n_joints; ++k) j[k] = in.joint(frame, k);
  return j;
}

// The body's forward direction on the ground at frame 0: left-to-right hips crossed with up
// (SMPL and Bandai both face +Z when the left hip is at +X). +Z when unknown.
static P3 initial_facing(const RenderInput& in, const SkeletonStyle& sk) {
  if (sk.left_hip < 0 || sk.right_hip < 0) return {0, 0, 1};
  P3 across = in.joint(0, sk.left_hip) - in.joint(0, sk.right_hip);
  P3 fwd{-across[2], 0, across[0]};  // across x up, with up = +Y
  double n = std::hypot(fwd[0], fwd[2]);
  return n > 1e-6 ? fwd * (1 / n) : P3{0, 0, 1};
}

MotionView make_motion_view(const RenderInput& in, double elevation_deg) {
  MotionView v;
  v.skeleton = skeleton_style(in.n_joints, in.parents);
  v.elevation = elevation_deg * kPi / 180;
  v.y_lo = 1e18, v.y_hi = -1e18;
  for (int t = 0; t < in.n_frames; ++t) {
    v.root_path.push_back(in.joint(t, 0));
    for (int j = 0; j < in.n_joints; ++j) {
      double y = in.joint(t, j)[1];
      v.y_lo = std::min(v.y_lo, y), v.y_hi = std::max(v.y_hi, y);
    }
  }
  v.floor = v.y_lo;
  // Principal direction of the root path on the ground (2x2 covariance of x, z).
  double mx = 0, mz = 0;
  for (const P3& p : v.root_path) mx += p[0], mz += p[2];
  mx /= in.n_frames, mz /= in.n_frames;
  double sxx = 0, sxz = 0, szz = 0;
  for (const P3& p : v.root_path)
    sxx += (p[0] - mx) * (p[0] - mx), sxz += (p[0] - mx) * (p[2] - mz), szz += (p[2] - mz) * (p[2] - mz);
  const double axis_angle = 0.5 * std::atan2(2 * sxz, sxx - szz);
  P3 axis{std::cos(axis_angle), 0, std::sin(axis_angle)};
  const P3 travel = v.root_path.back() - v.root_path.front();
  const double extent = 2 * std::sqrt(std::max(sxx, szz) / in.n_frames);
  P3 towards_eye;
  const P3 facing = initial_facing(in, v.skeleton);
  if (extent < 0.6) {
    // Mostly in place: a 3/4 view of the body's front (35 degrees off its facing).
    const double a = 35 * kPi / 180;
    towards_eye = {facing[0] * std::cos(a) - facing[2] * std::sin(a), 0,
                   facing[0] * std::sin(a) + facing[2] * std::cos(a)};
  } else {
    // Travelling: look across the path, from the side the body faces, turned 30 degrees towards
    // where it is going, so the path spreads over the picture and we see the figure's front.
    if (dot3(axis, travel) < 0) axis = axis * -1.0;
    P3 side{-axis[2], 0, axis[0]};
    if (dot3(side, facing) < 0) side = side * -1.0;
    towards_eye = side * std::cos(30 * kPi / 180) + axis * std::sin(30 * kPi / 180);
  }
  v.azimuth = std::atan2(towards_eye[0], towards_eye[2]);
  return v;
}

std::vector<P3> framing_points(const RenderInput& in, const MotionView& view, int frame) {
  std::vector<P3> pts = frame_joints(in, frame);
  const P3 r = in.joint(frame, 0);
  for (int dx = -1; dx <= 1; dx += 2)
    for (int dz = -1; dz <= 1; dz += 2) pts.push_back({r[0] + 0.3 * dx, view.floor, r[2] + 0.3 * dz});
  return pts;
}

bool path_is_long(const MotionView& view, double threshold_m) {
  double lo_x = 1e18, hi_x = -1e18, lo_z = 1e18, hi_z = -1e18;
  for (const P3& p : view.root_path)
    lo_x = std::min(lo_x, p[0]), hi_x = std::max(hi_x, p[0]), lo_z = std::min(lo_z, p[2]), hi_z = std::max(hi_z, p[2]);
  return std::max(hi_x - lo_x, hi_z - lo_z) > threshold_m;
}

// The root on the ground, averaged over a window of +-half frames (clamped at the ends).
static P3 smoothed_root(const MotionView& v, int frame, int half) {
  const int n = int(v.root_path.size());
  P3 s{0, 0, 0};
  int count = 0;
  for (int t = std::max(0, frame - half); t <= std::min(n - 1, frame + half); ++t) s = s + v.root_path[t], ++count;
  return s * (1.0 / count);
}

CameraTrack plan_cameras(const RenderInput& in, const MotionView& view, const std::vector<int>& frames, bool follow,
                         double smooth_seconds, double x0, double y0, double x1, double y1, double margin) {
  CameraTrack track;
  const double y_mid = (view.floor + view.y_hi) / 2;
  std::vector<std::vector<P3>> points;
  P3 lo{1e18, 1e18, 1e18}, hi{-1e18, -1e18, -1e18};
  for (int t : frames) {
    points.push_back(framing_points(in, view, t));
    for (const P3& p : points.back())
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  }
  const P3 centre = (lo + hi) * 0.5;
  const int half = std::max(0, int(std::lround(smooth_seconds * in.fps / 2)));
  for (int t : frames) {
    P3 target = follow ? smoothed_root(view, t, half) : centre;
    target[1] = y_mid;
    track.targets.push_back(target);
  }
  // Distance: ~3 radii of the content around its target (a moderate, natural perspective).
  double radius = 0.5;
  for (size_t i = 0; i < frames.size(); ++i)
    for (const P3& p : points[i]) {
      P3 d = p - track.targets[i];
      radius = std::max(radius, std::sqrt(dot3(d, d)));
    }
  for (const P3& target : track.targets)
    track.cameras.push_back(Camera::look_at(target, view.azimuth, view.elevation, 3.2 * radius));
  track.content_aspect = fit_to_points(track.cameras, points, x0, y0, x1, y1, margin);
  return track;
}

}  // namespace pcmdm::render
