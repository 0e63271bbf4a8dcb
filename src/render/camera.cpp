#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcmdm::render {

P3 operator+(const P3& a, const P3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
P3 operator-(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
P3 operator*(const P3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot3(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Camera Camera::look_at(const P3& target, double azimuth, double elevation, double distance) {
  Camera c;
  const P3 towards_eye{std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                       std::cos(elevation) * std::cos(azimuth)};
  c.eye = target + towards_eye * distance;
  c.forward = towards_eye * -1.0;
  c.right = {std::cos(azimuth), 0, -std::sin(azimuth)};  // forward x world up, normalised
  c.up = {c.right[1] * c.forward[2] - c.right[2] * c.forward[1], c.right[2] * c.forward[0] - c.right[0] * c.forward[2],
          c.right[0] * c.forward[1] - c.right[1] * c.forward[0]};
  return c;
}

P3 Camera::to_camera(const P3& p) const {
  P3 d = p - eye;
  return {dot3(d, right), dot3(d, up), dot3(d, forward)};
}

Vec2 Camera::project(const P3& p) const {
  P3 c = to_camera(p);
  double z = std::max(c[2], 1e-6);
  return {cx + f * c[0] / z, cy - f * c[1] / z};
}

P3 Camera::ray(double u, double v) const { return forward + right * ((u - cx) / f) + up * ((cy - v) / f); }

Camera Camera::translated(const P3& offset) const {
  Camera c = *this;
  c.eye = eye + offset;
  return c;
}

double fit_to_points(std::vector<Camera>& cameras, const std::vector<std::vector<P3>>& points, double x0, double y0,
                     double x1, double y1, double margin) {
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  for (size_t i = 0; i < cameras.size() && i < points.size(); ++i)
    for (const P3& p : points[i]) {
      P3 c = cameras[i].to_camera(p);
      double z = std::max(c[2], 1e-6);
      lo_x = std::min(lo_x, c[0] / z), hi_x = std::max(hi_x, c[0] / z);
      lo_y = std::min(lo_y, c[1] / z), hi_y = std::max(hi_y, c[1] / z);
    }
  if (!(hi_x >= lo_x)) lo_x = hi_x = lo_y = hi_y = 0;  // no points: any camera will do
  const double w = std::max(x1 - x0 - 2 * margin, 1.0), h = std::max(y1 - y0 - 2 * margin, 1.0);
  const double f = std::min(w / std::max(hi_x - lo_x, 1e-3), h / std::max(hi_y - lo_y, 1e-3));
  for (Camera& c : cameras) {
    c.f = f;
    c.cx = (x0 + x1) / 2 - f * (lo_x + hi_x) / 2;
    c.cy = (y0 + y1) / 2 + f * (lo_y + hi_y) / 2;
  }
  return std::max(hi_y - lo_y, 1e-3) / std::max(hi_x - lo_x, 1e-3);
}

}  // namespace pcmdm::render
