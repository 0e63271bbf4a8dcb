#pragma once
// glTF 2.0 binary (.glb) in plain C++: a skeleton and its motion as a skinned, animated figure
// that any viewer (Blender, three.js, the Khronos sample viewer) plays, and a reader of what the
// writer writes (for round trips and fuzzing). glTF is Y up, metres, right-handed.
#include <string>
#include <vector>

#include "motion/motion.h"
#include "motion/skeleton.h"

namespace pcmdm {

// One scene: an "Armature" node over one node per joint (its name; translation = rest offset in
// metres, the root's = its first-frame position; no rest rotation), a skin over the joints
// (inverse bind matrices of that rest pose), an animation "motion" (frame i at i / fps; per joint
// a LINEAR rotation channel, unit quaternions with frame-to-frame continuous sign; the root's
// translation channel) and a mesh "Body": a box per bone (joint to child, or to its End Site),
// a small cube on other leaves, each weighted fully to its joint.
// The skeleton must be Y up (up_axis 1: callers convert); lengths are scaled by metres_per_unit.
// Throws BadInput "glTF writer: ..." for a skeleton and motion that do not fit together, no
// frames, a non-positive fps, non-finite numbers or more than 65535 joints.
std::string format_glb(const Skeleton& skeleton, const Motion& motion);
void write_glb(const std::string& path, const Skeleton& skeleton, const Motion& motion);  // atomic

// What parse_glb reads back: the first skin's joints, in its order, and the first animation.
struct GlbContents {
  std::vector<std::string> names;
  std::vector<int> parents;             // -1 for joint 0, the only root; a parent precedes its child
  std::vector<Vec3> rest_translations;  // node translations, metres
  std::vector<double> times;            // seconds, one per frame, strictly increasing
  std::vector<Quat> rotations;          // [frame * J + joint], (w, x, y, z) as in rotation.h, unit
  std::vector<Vec3> root_translations;  // [frame], metres (the rest translation without a channel)

  int n_joints() const { return static_cast<int>(names.size()); }
  int n_frames() const { return static_cast<int>(times.size()); }
};

// Reads the GLB container, the first skin and the first animation; checks every length, index,
// count, type and byte range against the bytes present, and throws BadInput "<where>: ..." on
// anything malformed or outside what format_glb writes: every joint one LINEAR rotation channel,
// a translation channel only on the root, one time input shared by all, FLOAT data, no rest
// rotation, scale or matrix on a joint, translations within 1000 km. Memory is proportional to
// the input.
GlbContents parse_glb(const std::string& bytes, const std::string& where);

}  // namespace pcmdm
