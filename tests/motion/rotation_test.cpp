#include "motion/rotation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/npy.h"
#include "test_support.h"
#include "util/error.h"

namespace pcmdm {
namespace {

void expect_mat_near(const Mat3& a, const Mat3& b, double tol) {
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(a[i], b[i], tol) << "element " << i;
}

Mat3 mat_at(const std::vector<double>& v, size_t i) {
  Mat3 m;
  for (int k = 0; k < 9; ++k) m[k] = v[9 * i + k];
  return m;
}

TEST(Rotation, AxisAngleToMatrixMatchesReferenceTestvectors) {
  PCMDM_REQUIRE_SHARED(dir, "testvectors");
  const auto aa = read_npy(dir + "/rot_aa.npy").as_double();
  const auto mats = read_npy(dir + "/rot_matrix.npy").as_double();
  for (size_t i = 0; i < 10; ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    expect_mat_near(axis_angle_to_matrix({aa[3 * i], aa[3 * i + 1], aa[3 * i + 2]}), mat_at(mats, i), 1e-14);
  }
}

TEST(Rotation, Rotation6dIsFirstTwoRowsAsInReference) {
  PCMDM_REQUIRE_SHARED(dir, "testvectors");
  const auto mats = read_npy(dir + "/rot_matrix.npy").as_double();
  const auto d6 = read_npy(dir + "/rot_6d.npy").as_double();
  for (size_t i = 0; i < 10; ++i) {
    const Rot6d d = matrix_to_rotation_6d(mat_at(mats, i));
    for (int k = 0; k < 6; ++k) EXPECT_EQ(d[k], d6[6 * i + k]);
  }
}

TEST(Rotation, Rotation6dToMatrixMatchesReferenceGramSchmidt) {
  PCMDM_REQUIRE_SHARED(dir, "testvectors");
  const auto d6 = read_npy(dir + "/rot_6d.npy").as_double();
  const auto back = read_npy(dir + "/rot_6d_back.npy").as_double();
  for (size_t i = 0; i < 10; ++i) {
    Rot6d d;
    for (int k = 0; k < 6; ++k) d[k] = d6[6 * i + k];
    expect_mat_near(rotation_6d_to_matrix(d), mat_at(back, i), 1e-15);
  }
}

TEST(Rotation, MatrixToAxisAngleInvertsTestvectors) {
  PCMDM_REQUIRE_SHARED(dir, "testvectors");
  const auto aa = read_npy(dir + "/rot_aa.npy").as_double();
  const auto mats = read_npy(dir + "/rot_matrix.npy").as_double();
  // The sqrt-of-trace quaternion (as the reference computes it) loses ~1e-10 absolute at tiny angles.
  for (size_t i = 0; i < 10; ++i) {
    const Vec3 got = matrix_to_axis_angle(mat_at(mats, i));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], aa[3 * i + k], i == 1 ? 1e-9 : 1e-12) << "row " << i;
  }
}

TEST(Rotation, SmallAngleTaylorBranchIsContinuous) {
  // |aa| = 1e-6 * (1 - tiny) uses the series, just above uses sin: both give ~aa/2 in xyz.
  const Quat below = axis_angle_to_quaternion({0.999999e-6, 0, 0});
  const Quat above = axis_angle_to_quaternion({1.000001e-6, 0, 0});
  EXPECT_NEAR(below[1], 0.4999995e-6, 1e-18);
  EXPECT_NEAR(above[1], 0.5000005e-6, 1e-18);
  EXPECT_EQ(axis_angle_to_quaternion({0, 0, 0}), (Quat{1, 0, 0, 0}));
}

TEST(Rotation, QuarterTurnsAboutEachAxisAreHandComputed) {
  expect_mat_near(axis_rotation(2, M_PI / 2), {0, -1, 0, 1, 0, 0, 0, 0, 1}, 1e-16);
  expect_mat_near(axis_rotation(0, M_PI / 2), {1, 0, 0, 0, 0, -1, 0, 1, 0}, 1e-16);
  expect_mat_near(axis_rotation(1, M_PI / 2), {0, 0, 1, 0, 1, 0, -1, 0, 0}, 1e-16);
  const Vec3 y = apply(axis_rotation(2, M_PI / 2), {1, 0, 0});
  EXPECT_NEAR(y[1], 1.0, 1e-16);
}

TEST(Rotation, EulerZXYIsProductInChannelOrder) {
  // R = Rz(90) Rx(90): X -> Y, Y -> Z, Z -> X (worked out by hand).
  expect_mat_near(euler_to_matrix("ZXY", {90, 90, 0}), {0, 0, 1, 1, 0, 0, 0, 1, 0}, 1e-15);
  // Rz(30) Rx(45) Ry(60), written out: the first row is [cz cy - sz sx sy, -sz cx, cz sy + sz sx cy].
  const double cz = std::cos(M_PI / 6), sz = std::sin(M_PI / 6), sx = std::sin(M_PI / 4), cx = std::cos(M_PI / 4),
               sy = std::sin(M_PI / 3), cy = std::cos(M_PI / 3);
  const Mat3 r = euler_to_matrix("ZXY", {30, 45, 60});
  EXPECT_NEAR(r[0], cz * cy - sz * sx * sy, 1e-15);
  EXPECT_NEAR(r[1], -sz * cx, 1e-15);
  EXPECT_NEAR(r[2], cz * sy + sz * sx * cy, 1e-15);
  EXPECT_NEAR(r[0], 0.12682648404432229, 1e-15);
}

TEST(Rotation, EulerAgreesWithAxisAngleProductInAllOrders) {
  const char* orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
  const Vec3 deg{-35, 20, 110};
  for (const char* order : orders) {
    Mat3 expected = identity3();
    for (int i = 0; i < 3; ++i) {
      const int axis = order[i] - 'X';
      Vec3 aa{0, 0, 0};
      aa[axis] = deg[i] * M_PI / 180;
      expected = matmul(expected, axis_angle_to_matrix(aa));
    }
    SCOPED_TRACE(order);
    expect_mat_near(euler_to_matrix(order, deg), expected, 1e-14);
  }
}

TEST(Rotation, EulerRoundTripsInAllSixOrders) {
  const char* orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> wide(-179, 179), mid(-89, 89);
  for (const char* order : orders) {
    for (int trial = 0; trial < 50; ++trial) {
      const Vec3 deg{wide(rng), mid(rng), wide(rng)};
      const Vec3 back = matrix_to_euler(order, euler_to_matrix(order, deg));
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], deg[k], 1e-9) << order;
    }
  }
}

TEST(Rotation, EulerAtGimbalLockGivesTheSameMatrix) {
  const char* orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
  for (const char* order : orders) {
    for (double middle : {90.0, -90.0}) {
      const Mat3 r = euler_to_matrix(order, {25, middle, -40});
      SCOPED_TRACE(std::string(order) + " " + std::to_string(middle));
      expect_mat_near(euler_to_matrix(order, matrix_to_euler(order, r)), r, 1e-9);
    }
  }
}

TEST(Rotation, EulerRefusesOrdersThatAreNotTaitBryan) {
  EXPECT_THROW(euler_to_matrix("ZXZ", {0, 0, 0}), Error);
  EXPECT_THROW(euler_to_matrix("XY", {0, 0, 0}), Error);
  EXPECT_THROW(matrix_to_euler("ABC", identity3()), Error);
}

TEST(Rotation, Rotation6dOfSkewedInputIsOrthonormal) {
  const Mat3 r = rotation_6d_to_matrix({2, 0.1, 0, 0.3, 3, 0.2});
  expect_mat_near(matmul(r, transpose(r)), identity3(), 1e-15);
  EXPECT_NEAR(r[0], 2 / std::sqrt(4.01), 1e-15);  // first row is the normalised first vector
}

}  // namespace
}  // namespace pcmdm
