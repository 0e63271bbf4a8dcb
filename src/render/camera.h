#pragma once
// A pinhole camera for a Y-up world: it looks at a target from an azimuth (about +Y) and an
// elevation, and maps camera coordinates to pixels by u = cx + f x/z, v = cy - f y/z.
// fit_to_points() picks f, cx, cy so that every given point lands inside the viewport.
#include <array>
#include <vector>

#include "render/image.h"

namespace pcmdm::render {

using P3 = std::array<double, 3>;

struct Camera {
  P3 eye{0, 0, 5};
  P3 right{1, 0, 0}, up{0, 1, 0}, forward{0, 0, -1};  // orthonormal basis, forward into the scene
  double f = 500, cx = 160, cy = 160;

  // Camera at `distance` from `target`, seen from azimuth (radians; 0 = from +Z) and elevation.
  static Camera look_at(const P3& target, double azimuth, double elevation, double distance);
  P3 to_camera(const P3& p) const;  // (x right, y up, z depth)
  Vec2 project(const P3& p) const;
  double depth(const P3& p) const { return to_camera(p)[2]; }
  P3 ray(double u, double v) const;  // world direction through pixel position (u, v)
  Camera translated(const P3& offset) const;
};

// The same pose of camera for every frame, possibly moved along with the motion: camera i sees
// points[i]. Sets f, cx, cy (shared by all cameras) so that all points fit the rectangle
// [x0 + margin, x1 - margin] x [y0 + margin, y1 - margin] with the content centred.
// Returns the content's height / width before fitting (to size a picture to its content).
double fit_to_points(std::vector<Camera>& cameras, const std::vector<std::vector<P3>>& points, double x0, double y0,
                     double x1, double y1, double margin);

P3 operator+(const P3& a, const P3& b);
P3 operator-(const P3& a, const P3& b);
P3 operator*(const P3& a, double s);
double dot3(const P3& a, const P3& b);

}  // namespace pcmdm::render
