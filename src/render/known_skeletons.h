#pragma once
// What the renderer needs to know about a skeleton beyond its joint positions: the parents (to
// draw bones) and, for the skeletons pcmdm ships, which joints are the left and right side (drawn
// in two shades so the figure's facing is readable), the head and the hips.
#include <vector>

namespace pcmdm::render {

enum class Side { Centre, Left, Right };

struct SkeletonStyle {
  std::vector<int> parents;           // empty: draw the joints only
  std::vector<Side> sides;            // per joint
  int head = -1;                      // joint drawn as a larger disc
  int left_hip = -1, right_hip = -1;  // for the body's facing
};

std::vector<int> smpl_body_parents();  // 22 joints
std::vector<int> bandai_parents();     // 21 joints, Hips as root (joint_Root collapsed)
// Known parents by joint count (22 = SMPL body, 21 = Bandai), or empty when unknown.
std::vector<int> known_parents(int n_joints);
// Style for `parents` (the given list, or known_parents when empty); sides, head and hips are
// only filled in when the parents are one of the known skeletons.
SkeletonStyle skeleton_style(int n_joints, const std::vector<int>& parents);

}  // namespace pcmdm::render
