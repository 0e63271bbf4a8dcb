#include "motion/rotation.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"

namespace pcmdm {

Mat3 identity3() { return {1, 0, 0, 0, 1, 0, 0, 0, 1}; }

Mat3 matmul(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k)
      for (int col = 0; col < 3; ++col) c[3 * r + col] += a[3 * r + k] * b[3 * k + col];
  return c;
}

Mat3 transpose(const Mat3& a) { return {a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]}; }

Vec3 apply(const Mat3& r, const Vec3& v) {
  return {r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
          r[6] * v[0] + r[7] * v[1] + r[8] * v[2]};
}

Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// sin(angle/2)/angle, with the reference's Taylor expansion below |angle| = 1e-6.
static double sin_half_over_angle(double angle) {
  if (std::abs(angle) < 1e-6) return 0.5 - angle * angle / 48.0;
  return std::sin(0.5 * angle) / angle;
}

Quat axis_angle_to_quaternion(const Vec3& aa) {
  const double angle = norm(aa);
  const double s = sin_half_over_angle(angle);
  return {std::cos(0.5 * angle), aa[0] * s, aa[1] * s, aa[2] * s};
}

Vec3 quaternion_to_axis_angle(const Quat& q) {
  const double xyz_norm = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double angle = 2.0 * std::atan2(xyz_norm, q[0]);
  const double s = sin_half_over_angle(angle);
  return {q[1] / s, q[2] / s, q[3] / s};
}

Mat3 quaternion_to_matrix(const Quat& q) {
  const double r = q[0], i = q[1], j = q[2], k = q[3];
  const double two_s = 2.0 / (r * r + i * i + j * j + k * k);
  return {1 - two_s * (j * j + k * k), two_s * (i * j - k * r),     two_s * (i * k + j * r),
          two_s * (i * j + k * r),     1 - two_s * (i * i + k * k), two_s * (j * k - i * r),
          two_s * (i * k - j * r),     two_s * (j * k + i * r),     1 - two_s * (i * i + j * j)};
}

static double sqrt_positive_part(double x) { return x > 0 ? std::sqrt(x) : 0.0; }
// The reference's _copysign: flips a when the signs of a and b differ, treating -0 as positive.
static double copysign_ref(double a, double b) { return ((a < 0) != (b < 0)) ? -a : a; }

Quat matrix_to_quaternion(const Mat3& m) {
  const double m00 = m[0], m11 = m[4], m22 = m[8];
  const double w = 0.5 * sqrt_positive_part(1 + m00 + m11 + m22);
  const double x = 0.5 * sqrt_positive_part(1 + m00 - m11 - m22);
  const double y = 0.5 * sqrt_positive_part(1 - m00 + m11 - m22);
  const double z = 0.5 * sqrt_positive_part(1 - m00 - m11 + m22);
  return {w, copysign_ref(x, m[7] - m[5]), copysign_ref(y, m[2] - m[6]), copysign_ref(z, m[3] - m[1])};
}

Mat3 axis_angle_to_matrix(const Vec3& aa) { return quaternion_to_matrix(axis_angle_to_quaternion(aa)); }
Vec3 matrix_to_axis_angle(const Mat3& m) { return quaternion_to_axis_angle(matrix_to_quaternion(m)); }

Rot6d matrix_to_rotation_6d(const Mat3& m) { return {m[0], m[1], m[2], m[3], m[4], m[5]}; }

// F.normalize: x / max(|x|, eps).
static Vec3 normalize_eps(const Vec3& v) { return scale(v, 1.0 / std::max(norm(v), 1e-12)); }

Mat3 rotation_6d_to_matrix(const Rot6d& d) {
  const Vec3 a1{d[0], d[1], d[2]}, a2{d[3], d[4], d[5]};
  const Vec3 b1 = normalize_eps(a1);
  const Vec3 b2 = normalize_eps(sub(a2, scale(b1, dot(b1, a2))));
  const Vec3 b3 = cross(b1, b2);
  return {b1[0], b1[1], b1[2], b2[0], b2[1], b2[2], b3[0], b3[1], b3[2]};
}

Mat3 axis_rotation(int axis, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  switch (axis) {
    case 0:
      return {1, 0, 0, 0, c, -s, 0, s, c};
    case 1:
      return {c, 0, s, 0, 1, 0, -s, 0, c};
    case 2:
      return {c, -s, 0, s, c, 0, 0, 0, 1};
  }
  fail_internal("axis_rotation: axis must be 0, 1 or 2, got " + std::to_string(axis));
}

// "ZXY" -> {2, 0, 1}; refuses anything but the 6 Tait-Bryan orders.
static std::array<int, 3> euler_axes(const std::string& order) {
  check_input(order.size() == 3, "rotation order '" + order + "'", "expected three letters of XYZ");
  std::array<int, 3> axes{};
  for (int i = 0; i < 3; ++i) {
    const char c = order[i];
    check_input(c == 'X' || c == 'Y' || c == 'Z' || c == 'x' || c == 'y' || c == 'z', "rotation order '" + order + "'",
                "expected only the letters X, Y, Z");
    axes[i] = (c == 'X' || c == 'x') ? 0 : (c == 'Y' || c == 'y') ? 1 : 2;
  }
  check_input(axes[0] != axes[1] && axes[1] != axes[2] && axes[0] != axes[2], "rotation order '" + order + "'",
              "expected each of X, Y, Z once");
  return axes;
}

constexpr double kDegToRad = M_PI / 180.0;

Mat3 euler_to_matrix(const std::string& order, const Vec3& degrees) {
  const auto axes = euler_axes(order);
  Mat3 r = identity3();
  for (int i = 0; i < 3; ++i) r = matmul(r, axis_rotation(axes[i], degrees[i] * kDegToRad));
  return r;
}

// For R = R_a(x) R_b(y) R_c(z) with (a, b, c) a permutation of the axes and sign = its parity
// (+1 for cyclic XYZ, YZX, ZXY), R[a][c] = sign * sin(y); the other two angles follow from the
// row a and the column c (or, at gimbal lock, from the a-b block with z = 0).
Vec3 matrix_to_euler(const std::string& order, const Mat3& m) {
  const auto axes = euler_axes(order);
  const int a = axes[0], b = axes[1], c = axes[2];
  const double sign = ((b - a + 3) % 3 == 1) ? 1.0 : -1.0;
  auto at = [&](int r, int col) { return m[3 * r + col]; };
  const double sy = std::clamp(sign * at(a, c), -1.0, 1.0);
  const double y = std::asin(sy);
  double x, z;
  if (std::abs(sy) < 1.0 - 1e-12) {
    x = std::atan2(-sign * at(b, c), at(c, c));
    z = std::atan2(-sign * at(a, b), at(a, a));
  } else {
    z = 0.0;
    x = std::atan2(sign * at(c, b), at(b, b));
  }
  return {x / kDegToRad, y / kDegToRad, z / kDegToRad};
}

}  // namespace pcmdm
