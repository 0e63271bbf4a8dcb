#pragma once
// A motion: per-frame local joint rotations and the root position, at a frame rate.
#include <vector>

#include "motion/rotation.h"
#include "motion/skeleton.h"

namespace pcmdm {

struct Motion {
  double fps = 30.0;
  int n_frames = 0;
  int n_joints = 0;
  std::vector<Mat3> rotations;       // [frame * n_joints + joint], local to the parent; joint 0 global
  std::vector<Vec3> root_positions;  // [frame], in the skeleton's unit

  const Mat3& rotation(int frame, int joint) const { return rotations[size_t(frame) * n_joints + joint]; }
  Mat3& rotation(int frame, int joint) { return rotations[size_t(frame) * n_joints + joint]; }
  void resize(int frames, int joints);
  Motion slice(int first_frame, int count) const;
};

// World positions [frame * J + joint] in the skeleton's unit.
std::vector<Vec3> forward_kinematics(const Skeleton& skeleton, const Motion& motion);

// Resample to `target_fps` (linear root positions, slerp of rotations). Output frame i is at
// source time i * fps / target_fps; frames landing on a source frame are copied exactly (so
// 120 -> 30 fps gives frames[::4]); the output spans the same duration, never extrapolates.
Motion resample(const Motion& motion, double target_fps);

// The whole motion moved rigidly: root rotation R -> rotation * R, root position p ->
// rotation * p + translation (e.g. to put a canonicalised motion back in its world heading).
Motion transform_root(const Motion& motion, const Mat3& rotation, const Vec3& translation);

}  // namespace pcmdm
