#include "render/scene.h"

#include <algorithm>
#include <cmath>

namespace pcmdm::render {

Color segment_color(int segment) {
  static const uint32_t colors[] = {0x2f6fdf, 0xe8702a, 0x2a9d5c, 0xd0364b, 0x8a5cc7,
                                    0x1f9fb3, 0xc2559e, 0x9a7a2d, 0x5d6b7a, 0x6aa82e};
  const int n = int(sizeof colors / sizeof colors[0]);
  return hex_color(colors[((segment % n) + n) % n]);
}

void draw_sky(Image& img, const SceneStyle& style) { vertical_gradient(img, style.sky_top, style.sky_bottom); }

static double smoothstep(double e0, double e1, double x) {
  double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// Where the ray through pixel (u, v) meets the floor, or false when it misses (sky).
static bool hit_floor(const Camera& cam, double u, double v, double floor, P3* hit) {
  P3 d = cam.ray(u, v);
  if (d[1] > -1e-9) return false;
  double t = (floor - cam.eye[1]) / d[1];
  if (t <= 0) return false;
  *hit = cam.eye + d * t;
  return true;
}

// Grid line coverage of a pixel whose footprint on the floor is `fp` across the lines: the
// overlap of a line (at least one pixel wide) with the pixel, weakened when the true line is
// thinner than the pixel and faded out before lines crowd into moire.
static void grid_terms(double fp, const SceneStyle& s, float* reach, float* inv_fp, float* strength) {
  const double w = std::max(s.grid_line_width, fp);
  *reach = float(w / 2 + fp / 2);
  *inv_fp = float(1 / fp);
  *strength = float(std::min(1.0, s.grid_line_width / fp * 1.6) * (1 - smoothstep(0.12, 0.35, fp / s.grid_spacing)));
}

static float grid_coverage(double x, float reach, float inv_fp, float strength, double spacing) {
  if (strength <= 0) return 0;
  const double q = x / spacing;
  const double dist = std::abs(q - std::floor(q + 0.5)) * spacing;
  return std::clamp(float((reach - dist) * inv_fp), 0.f, 1.f) * strength;
}

FloorView::FloorView(const Camera& cam, double floor, int width, int height, const SceneStyle& style) : style_(style) {
  // Floor hits of the pixel centres of two rows (and one column past the edge), so that each
  // pixel's footprint comes from its right and lower neighbours without casting extra rays.
  const int w = width;
  std::vector<P3> row(w + 1), below(w + 1);
  std::vector<char> hit_row(w + 1), hit_below(w + 1);
  auto cast_row = [&](double v, std::vector<P3>& hits, std::vector<char>& ok) {
    for (int u = 0; u <= w; ++u) ok[u] = hit_floor(cam, u + 0.5, v, floor, &hits[u]);
  };
  cast_row(0.5, row, hit_row);
  for (int v = 0; v < height; ++v) {
    cast_row(v + 1.5, below, hit_below);
    for (int u = 0; u < w; ++u) {
      if (!hit_row[u]) continue;
      const P3& p = row[u];
      double fx = 1e9, fz = 1e9;
      if (hit_row[u + 1] && hit_below[u]) {
        fx = std::abs(row[u + 1][0] - p[0]) + std::abs(below[u][0] - p[0]);
        fz = std::abs(row[u + 1][2] - p[2]) + std::abs(below[u][2] - p[2]);
      }
      Pixel px{u, v, float(p[0] - cam.eye[0]), float(p[2] - cam.eye[2]), 0, 0, 0, 0, 0, 0};
      grid_terms(std::max(fx, 1e-6), style, &px.reach_x, &px.inv_fp_x, &px.strength_x);
      grid_terms(std::max(fz, 1e-6), style, &px.reach_z, &px.inv_fp_z, &px.strength_z);
      pixels_.push_back(px);
    }
    std::swap(row, below);
    std::swap(hit_row, hit_below);
  }
}

void FloorView::draw(Image& img, const Camera& cam, const GroundRegion& g) const {
  for (const Pixel& px : pixels_) {
    if (!img.contains(px.x, px.y)) continue;
    const double x = cam.eye[0] + px.off_x, z = cam.eye[2] + px.off_z;
    const double dx = x - g.centre_x, dz = z - g.centre_z;
    const double alpha = 1 - smoothstep(0.6 * g.radius, g.radius, std::sqrt(dx * dx + dz * dz));
    if (alpha <= 0) continue;
    const double sp = style_.grid_spacing;
    const float line = std::max(grid_coverage(x, px.reach_x, px.inv_fp_x, px.strength_x, sp),
                                grid_coverage(z, px.reach_z, px.inv_fp_z, px.strength_z, sp));
    img.blend(px.x, px.y, mix(style_.ground, style_.grid, line), float(alpha));
  }
}

void draw_ground(Image& img, const Camera& cam, const GroundRegion& g, const SceneStyle& s) {
  FloorView(cam, g.height, img.width, img.height, s).draw(img, cam, g);
}

void draw_contact_shadow(Image& img, const Camera& cam, const P3& centre, double floor, double radius, float strength) {
  double lo_u = 1e18, hi_u = -1e18, lo_v = 1e18, hi_v = -1e18;
  for (int dx = -1; dx <= 1; dx += 2)
    for (int dz = -1; dz <= 1; dz += 2) {
      P3 c{centre[0] + dx * radius, floor, centre[2] + dz * radius};
      if (cam.depth(c) <= 1e-3) return;
      Vec2 q = cam.project(c);
      lo_u = std::min(lo_u, q.x), hi_u = std::max(hi_u, q.x), lo_v = std::min(lo_v, q.y), hi_v = std::max(hi_v, q.y);
    }
  const Color dark = hex_color(0x3a4250);
  for (int v = std::max(0, int(lo_v)); v < std::min(img.height, int(std::ceil(hi_v)) + 1); ++v)
    for (int u = std::max(0, int(lo_u)); u < std::min(img.width, int(std::ceil(hi_u)) + 1); ++u) {
      P3 p;
      if (!hit_floor(cam, u + 0.5, v + 0.5, floor, &p)) continue;
      const double dx = p[0] - centre[0], dz = p[2] - centre[2];
      const double r = std::sqrt(dx * dx + dz * dz) / radius;
      if (r < 1) img.blend(u, v, dark, strength * float((1 - r * r) * (1 - r * r)));
    }
}

void draw_ground_path(Image& img, const Camera& cam, const std::vector<P3>& points, double floor,
                      const std::vector<Color>& colors, double width_px) {
  for (size_t i = 1; i < points.size(); ++i) {
    P3 a{points[i - 1][0], floor, points[i - 1][2]}, b{points[i][0], floor, points[i][2]};
    if (cam.depth(a) <= 1e-3 || cam.depth(b) <= 1e-3) continue;
    draw_line(img, cam.project(a), cam.project(b), width_px, colors[std::min(i, colors.size() - 1)]);
  }
}

namespace {
struct Stroke {
  double depth;
  int joint, parent;  // parent < 0: a joint disc
};
}  // namespace

static Color side_shade(const Color& c, Side side) {
  if (side == Side::Left) return mix(c, hex_color(0x101828), 0.28f);
  if (side == Side::Right) return mix(c, hex_color(0xffffff), 0.22f);
  return c;
}

void draw_figure(Image& img, const Camera& cam, const std::vector<P3>& joints, const SkeletonStyle& sk,
                 const FigureStyle& style) {
  const int n = int(joints.size());
  std::vector<Stroke> strokes;
  for (int j = 0; j < n; ++j) {
    int p = j < int(sk.parents.size()) ? sk.parents[j] : -1;
    if (p >= 0 && p < n) strokes.push_back({(cam.depth(joints[j]) + cam.depth(joints[p])) / 2, j, p});
    strokes.push_back({cam.depth(joints[j]) - 1e-4, j, -1});
  }
  std::sort(strokes.begin(), strokes.end(), [](const Stroke& a, const Stroke& b) { return a.depth > b.depth; });
  const Color outline = mix(style.color, hex_color(0x000000), 0.5f);
  for (const Stroke& s : strokes) {
    if (s.depth <= 1e-3) continue;
    const double px_per_m = cam.f / s.depth;
    const Side side = s.joint < int(sk.sides.size()) ? sk.sides[s.joint] : Side::Centre;
    const Color fill = side_shade(style.color, side);
    Vec2 a = cam.project(joints[s.joint]);
    if (s.parent >= 0) {
      Vec2 b = cam.project(joints[s.parent]);
      double w = std::max(1.5, 2 * style.bone_radius * px_per_m);
      if (style.outline) draw_line(img, a, b, w + 2, outline);
      draw_line(img, a, b, w, fill);
    } else {
      double r = std::max(1.2, (s.joint == sk.head ? style.head_radius : style.joint_radius) * px_per_m);
      if (style.outline) draw_disc(img, a, r + 1, outline);
      draw_disc(img, a, r, s.joint == sk.head ? style.color : fill);
    }
  }
}

}  // namespace pcmdm::render
