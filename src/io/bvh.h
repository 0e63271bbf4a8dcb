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
                      // (components without a channel come from the root's OFFSET)
  // Per joint: position channels that vary over time (besides the root's) are not representable
  // by a Skeleton+Motion; the reader keeps the joint's first-frame position as its offset.
};

struct BvhReadOptions {
  double metres_per_unit = 0.01;  // BVH files are usually centimetres
  // Drop a root joint whose channels are all zero for every frame (Bandai's "joint_Root") and make
  // its only child the root, carrying its position channels as the root position.
  bool collapse_static_root = true;
  // Also drop such a root (one child joint, no End Site) when it moves, composing its motion into
  // the child's: position = p_root + R_root p_child, rotation = R_root R_child (exact for forward
  // kinematics). Bandai needs it: in a few clips joint_Root carries the travel.
  bool collapse_moving_root = false;
};

// Motion::fps = 1 / Frame Time, snapped to the nearest integer within 0.01% (0.0333333 -> 30).
// Position channels replace the OFFSET (as Blender reads them). Limits: 1024 joints, 10 million
// frames, 4 MiB per line, memory proportional to the input; NaN/Inf, wrong value counts, bad
// numbers, truncation and frame-count mismatches are BadInput "<where>: line N: ...".
BvhClip parse_bvh(const std::string& text, const std::string& where, const BvhReadOptions& opt = {});
BvhClip read_bvh(const std::string& path, const BvhReadOptions& opt = {});

// Writes root position + ZXY... rotation channels (order `rotation_order`, default "ZXY") for
// every joint, in the skeleton's unit. Blender and other tools import it. Joints are written in
// depth-first order (children in index order), the order a reader gives them back in; the root's
// OFFSET is written as 0 (its position channels place it); every leaf gets an End Site (its
// end_sites entry, or 0 0 0).
std::string format_bvh(const Skeleton& skeleton, const Motion& motion, const std::string& rotation_order = "ZXY");
void write_bvh(const std::string& path, const Skeleton& skeleton, const Motion& motion,
               const std::string& rotation_order = "ZXY");  // atomic

}  // namespace pcmdm
