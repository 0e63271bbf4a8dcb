#pragma once
// BVH reader and writer in plain C++: any channel layout and rotation order, including files where
// every joint has 6 channels (Bandai) and the CMU layout (3 root position channels).
#include <string>
#include <vector>

#include "motion/motion.h"
#include "motion/skeleton.h"

namespace pcmdm {

struct BvhClip {
  Skeleton skeleton;  // up_axis = 1 (Y), metres_per_unit as given by the caller (default 0.01)
  Motion motion;      // local rotations; root_positions from the root's position channels
  // Per joint: position channels that vary over time (besides the root's) are not representable
  // by a Skeleton+Motion; the reader keeps the joint's first-frame position as its offset.
};

struct BvhReadOptions {
  double metres_per_unit = 0.01;  // BVH files are usually centimetres
  // Drop a root joint whose channels are all zero for every frame (Bandai's "joint_Root") and make
  // its only child the root, carrying its position channels as the root position.
  bool collapse_static_root = true;
};

BvhClip parse_bvh(const std::string& text, const std::string& where, const BvhReadOptions& opt = {});
BvhClip read_bvh(const std::string& path, const BvhReadOptions& opt = {});

// Writes root position + ZXY... rotation channels (order `rotation_order`, default "ZXY") for
// every joint, in the skeleton's unit. Blender and other tools import it.
std::string format_bvh(const Skeleton& skeleton, const Motion& motion,
                       const std::string& rotation_order = "ZXY");
void write_bvh(const std::string& path, const Skeleton& skeleton, const Motion& motion,
               const std::string& rotation_order = "ZXY");  // atomic

}  // namespace pcmdm
