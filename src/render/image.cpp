#include "render/image.h"

#include <algorithm>
#include <cmath>

namespace pcmdm::render {

Color mix(const Color& a, const Color& b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

Color hex_color(uint32_t rgb) { return {float((rgb >> 16) & 255), float((rgb >> 8) & 255), float(rgb & 255)}; }

static uint8_t to_byte(float v) { return v <= 0.f ? 0 : v >= 255.f ? 255 : uint8_t(v + 0.5f); }

Image::Image(int w, int h, const Color& fill) : width(w), height(h), rgb(size_t(w) * h * 3) {
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    rgb[3 * i] = to_byte(fill.r);
    rgb[3 * i + 1] = to_byte(fill.g);
    rgb[3 * i + 2] = to_byte(fill.b);
  }
}

Color Image::color_at(int x, int y) const {
  const uint8_t* p = pixel(x, y);
  return {float(p[0]), float(p[1]), float(p[2])};
}

void Image::set(int x, int y, const Color& c) {
  uint8_t* p = pixel(x, y);
  p[0] = to_byte(c.r);
  p[1] = to_byte(c.g);
  p[2] = to_byte(c.b);
}

void Image::blend(int x, int y, const Color& c, float alpha) {
  if (alpha <= 0.f || !contains(x, y)) return;
  if (alpha >= 1.f) return set(x, y, c);
  set(x, y, mix(color_at(x, y), c, alpha));
}

void fill_rect(Image& img, int x0, int y0, int x1, int y1, const Color& c, float alpha) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, img.width), y1 = std::min(y1, img.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) img.blend(x, y, c, alpha);
}

void vertical_gradient(Image& img, const Color& top, const Color& bottom) {
  for (int y = 0; y < img.height; ++y) {
    Color c = mix(top, bottom, img.height > 1 ? float(y) / float(img.height - 1) : 0.f);
    for (int x = 0; x < img.width; ++x) img.set(x, y, c);
  }
}

static double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  double dx = b.x - a.x, dy = b.y - a.y;
  double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  double ex = p.x - (a.x + t * dx), ey = p.y - (a.y + t * dy);
  return std::sqrt(ex * ex + ey * ey);
}

// Coverage of a pixel by a shape at signed distance (d - r): 1 inside, 0 one pixel outside.
static float coverage(double d, double r) { return float(std::clamp(r + 0.5 - d, 0.0, 1.0)); }

void draw_line(Image& img, Vec2 a, Vec2 b, double width, const Color& c, float alpha) {
  if (!std::isfinite(a.x + a.y + b.x + b.y)) return;
  const double r = std::max(width, 0.5) / 2;
  int x0 = int(std::floor(std::min(a.x, b.x) - r - 1)), x1 = int(std::ceil(std::max(a.x, b.x) + r + 1));
  int y0 = int(std::floor(std::min(a.y, b.y) - r - 1)), y1 = int(std::ceil(std::max(a.y, b.y) + r + 1));
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, img.width), y1 = std::min(y1, img.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      img.blend(x, y, c, alpha * coverage(distance_to_segment({x + 0.5, y + 0.5}, a, b), r));
}

void draw_disc(Image& img, Vec2 centre, double radius, const Color& c, float alpha) {
  draw_line(img, centre, centre, 2 * radius, c, alpha);
}

void draw_polyline(Image& img, const std::vector<Vec2>& pts, double width, const Color& c, float alpha) {
  for (size_t i = 1; i < pts.size(); ++i) draw_line(img, pts[i - 1], pts[i], width, c, alpha);
}

void paste(Image& dst, const Image& src, int x0, int y0) {
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x)
      if (dst.contains(x0 + x, y0 + y)) {
        const uint8_t* s = src.pixel(x, y);
        uint8_t* d = dst.pixel(x0 + x, y0 + y);
        d[0] = s[0], d[1] = s[1], d[2] = s[2];
      }
}

}  // namespace pcmdm::render
