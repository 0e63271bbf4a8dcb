#pragma once
// Rotations in plain C++ (no LibTorch): axis-angle, quaternion, matrix, 6D, Euler.
// Conventions follow the reference code (pytorch3d): matrices are row-major and act on column
// vectors (v' = R v); quaternions are (w, x, y, z); the 6D representation is the first two ROWS
// of the matrix, flattened [R00 R01 R02 R10 R11 R12], and goes back to a matrix by Gram-Schmidt.
#include <array>
#include <string>

namespace pcmdm {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<double, 9>;  // row-major: m[3*r + c]
using Quat = std::array<double, 4>;  // w, x, y, z
using Rot6d = std::array<double, 6>;

Mat3 identity3();
Mat3 matmul(const Mat3& a, const Mat3& b);
Mat3 transpose(const Mat3& a);
Vec3 apply(const Mat3& r, const Vec3& v);
Vec3 add(const Vec3& a, const Vec3& b);
Vec3 sub(const Vec3& a, const Vec3& b);
Vec3 scale(const Vec3& a, double s);
double dot(const Vec3& a, const Vec3& b);
Vec3 cross(const Vec3& a, const Vec3& b);
double norm(const Vec3& a);

Quat axis_angle_to_quaternion(const Vec3& aa);  // Taylor branch for |aa| < 1e-6, as the reference
Vec3 quaternion_to_axis_angle(const Quat& q);
Mat3 quaternion_to_matrix(const Quat& q);
Quat matrix_to_quaternion(const Mat3& m);  // sqrt-positive-part with copysign, as pytorch3d
Mat3 axis_angle_to_matrix(const Vec3& aa);
Vec3 matrix_to_axis_angle(const Mat3& m);
Rot6d matrix_to_rotation_6d(const Mat3& m);
Mat3 rotation_6d_to_matrix(const Rot6d& d);    // Gram-Schmidt, normalise with eps 1e-12
Mat3 axis_rotation(int axis, double radians);  // about X (0), Y (1) or Z (2)

// Euler angles as BVH channels give them: `order` is the channel order, e.g. "ZXY" for
// "Zrotation Xrotation Yrotation", and the matrix is R = R_Z(a0) R_X(a1) R_Y(a2) (angles in degrees,
// in channel order). euler_from_matrix is its inverse (any of the 6 Tait-Bryan orders).
Mat3 euler_to_matrix(const std::string& order, const Vec3& degrees);
Vec3 matrix_to_euler(const std::string& order, const Mat3& m);

}  // namespace pcmdm
