#pragma once
// A skeleton: joint names, parents (a parent always comes before its child), rest offsets in the
// parent's frame, the up axis and the unit. SMPL data and BVH skeletons are the same thing here.
#include <string>
#include <vector>

#include "motion/rotation.h"

namespace pcmdm {

struct Skeleton {
  std::vector<std::string> names;
  std::vector<int> parents;     // -1 for the root (joint 0)
  std::vector<Vec3> offsets;    // rest offset of each joint from its parent, in `unit`s
  std::vector<Vec3> end_sites;  // per joint: BVH End Site offset, or {0,0,0} if none
  std::vector<bool> has_end_site;
  int up_axis = 1;               // 1 = Y up (BVH), 2 = Z up (SMPL/AMASS)
  double metres_per_unit = 1.0;  // 0.01 for centimetres

  int n_joints() const { return static_cast<int>(names.size()); }
  int index_of(const std::string& name) const;  // -1 if absent
  // Throws BadInput naming `where` if sizes disagree or a parent does not precede its child.
  void validate(const std::string& where) const;

  // The neutral SMPL 22-joint body (Z-up, metres), for AMASS/BABEL data without SMPL model files.
  static Skeleton smpl_neutral();
};

}  // namespace pcmdm
