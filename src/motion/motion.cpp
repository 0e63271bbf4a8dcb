#include "motion/motion.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"

namespace pcmdm {

void Motion::resize(int frames, int joints) {
  if (frames < 0 || joints < 0) fail_internal("Motion::resize: negative size");
  n_frames = frames;
  n_joints = joints;
  rotations.assign(size_t(frames) * joints, identity3());
  root_positions.assign(size_t(frames), Vec3{0, 0, 0});
}

Motion Motion::slice(int first_frame, int count) const {
  if (first_frame < 0 || count < 0 || first_frame + count > n_frames)
    fail_internal("Motion::slice: frames [" + std::to_string(first_frame) + ", " + std::to_string(first_frame + count) +
                  ") outside a motion of " + std::to_string(n_frames));
  Motion out;
  out.fps = fps;
  out.n_frames = count;
  out.n_joints = n_joints;
  out.rotations.assign(rotations.begin() + size_t(first_frame) * n_joints,
                       rotations.begin() + size_t(first_frame + count) * n_joints);
  out.root_positions.assign(root_positions.begin() + first_frame, root_positions.begin() + first_frame + count);
  return out;
}

static void check_sizes(const Skeleton& skeleton, const Motion& motion) {
  if (motion.n_joints != skeleton.n_joints() || motion.rotations.size() != size_t(motion.n_frames) * motion.n_joints ||
      motion.root_positions.size() != size_t(motion.n_frames))
    fail_internal("motion of " + std::to_string(motion.n_joints) + " joints does not fit a skeleton of " +
                  std::to_string(skeleton.n_joints()));
}

// Root at root_positions[t]; a child at parent + R_world(parent) offset; R_world = R_world(parent) R_local.
std::vector<Vec3> forward_kinematics(const Skeleton& skeleton, const Motion& motion) {
  check_sizes(skeleton, motion);
  const int J = motion.n_joints;
  std::vector<Vec3> positions(size_t(motion.n_frames) * J);
  std::vector<Mat3> world(J);
  for (int t = 0; t < motion.n_frames; ++t) {
    Vec3* p = positions.data() + size_t(t) * J;
    for (int j = 0; j < J; ++j) {
      const int parent = skeleton.parents[j];
      if (parent < 0) {
        world[j] = motion.rotation(t, j);
        p[j] = motion.root_positions[t];
      } else {
        world[j] = matmul(world[parent], motion.rotation(t, j));
        p[j] = add(p[parent], apply(world[parent], skeleton.offsets[j]));
      }
    }
  }
  return positions;
}

Motion transform_root(const Motion& motion, const Mat3& rotation, const Vec3& translation) {
  Motion out = motion;
  for (int t = 0; t < motion.n_frames; ++t) {
    out.rotation(t, 0) = matmul(rotation, motion.rotation(t, 0));
    out.root_positions[t] = add(apply(rotation, motion.root_positions[t]), translation);
  }
  return out;
}

// Spherical linear interpolation along the shorter arc; falls back to a normalised lerp when
// the two are almost equal.
static Quat slerp(Quat a, Quat b, double u) {
  double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (d < 0) {
    for (double& x : b) x = -x;
    d = -d;
  }
  double wa = 1 - u, wb = u;
  if (d < 1 - 1e-12) {
    const double omega = std::acos(std::min(d, 1.0));
    wa = std::sin((1 - u) * omega) / std::sin(omega);
    wb = std::sin(u * omega) / std::sin(omega);
  }
  Quat q{wa * a[0] + wb * b[0], wa * a[1] + wb * b[1], wa * a[2] + wb * b[2], wa * a[3] + wb * b[3]};
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& x : q) x /= n;
  return q;
}

// Output frame i sits at source time i * fps / target_fps (in source frames); frames that land on
// a source frame are copied exactly, so 120 -> 30 fps is frames[::4].
Motion resample(const Motion& motion, double target_fps) {
  if (!(target_fps > 0) || !(motion.fps > 0)) fail_internal("resample: frame rates must be positive");
  if (target_fps == motion.fps || motion.n_frames == 0) {
    Motion out = motion;
    out.fps = target_fps;
    return out;
  }
  const double duration_frames = double(motion.n_frames - 1) * target_fps / motion.fps;
  const int count = int(std::floor(duration_frames + 1e-9)) + 1;
  Motion out;
  out.resize(count, motion.n_joints);
  out.fps = target_fps;
  for (int i = 0; i < count; ++i) {
    const double t = double(i) * motion.fps / target_fps;
    const int f0 = std::min(int(std::floor(t + 1e-9)), motion.n_frames - 1);
    const double u = std::max(0.0, t - f0);
    if (u < 1e-9 || f0 + 1 >= motion.n_frames) {
      out.root_positions[i] = motion.root_positions[f0];
      for (int j = 0; j < motion.n_joints; ++j) out.rotation(i, j) = motion.rotation(f0, j);
      continue;
    }
    out.root_positions[i] = add(scale(motion.root_positions[f0], 1 - u), scale(motion.root_positions[f0 + 1], u));
    for (int j = 0; j < motion.n_joints; ++j) {
      const Quat q =
          slerp(matrix_to_quaternion(motion.rotation(f0, j)), matrix_to_quaternion(motion.rotation(f0 + 1, j)), u);
      out.rotation(i, j) = quaternion_to_matrix(q);
    }
  }
  return out;
}

}  // namespace pcmdm
