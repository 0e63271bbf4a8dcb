#include "render/known_skeletons.h"

namespace pcmdm::render {

// SMPL: pelvis, L/R hip, spine1, L/R knee, spine2, L/R ankle, spine3, L/R foot, neck,
// L/R collar, head, L/R shoulder, L/R elbow, L/R wrist.
std::vector<int> smpl_body_parents() {
  return {-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19};
}

// Bandai: Hips Spine Chest Neck Head Shoulder_L UpperArm_L LowerArm_L Hand_L Shoulder_R
// UpperArm_R LowerArm_R Hand_R UpperLeg_L LowerLeg_L Foot_L Toes_L UpperLeg_R LowerLeg_R Foot_R
// Toes_R.
std::vector<int> bandai_parents() { return {-1, 0, 1, 2, 3, 2, 5, 6, 7, 2, 9, 10, 11, 0, 13, 14, 15, 0, 17, 18, 19}; }

std::vector<int> known_parents(int n_joints) {
  if (n_joints == 22) return smpl_body_parents();
  if (n_joints == 21) return bandai_parents();
  return {};
}

static void mark(SkeletonStyle& s, std::initializer_list<int> joints, Side side) {
  for (int j : joints) s.sides[j] = side;
}

SkeletonStyle skeleton_style(int n_joints, const std::vector<int>& parents) {
  SkeletonStyle s;
  s.parents = parents.empty() ? known_parents(n_joints) : parents;
  s.sides.assign(n_joints, Side::Centre);
  if (s.parents == smpl_body_parents() && n_joints == 22) {
    mark(s, {1, 4, 7, 10, 13, 16, 18, 20}, Side::Left);
    mark(s, {2, 5, 8, 11, 14, 17, 19, 21}, Side::Right);
    s.head = 15, s.left_hip = 1, s.right_hip = 2;
  } else if (s.parents == bandai_parents() && n_joints == 21) {
    mark(s, {5, 6, 7, 8, 13, 14, 15, 16}, Side::Left);
    mark(s, {9, 10, 11, 12, 17, 18, 19, 20}, Side::Right);
    s.head = 4, s.left_hip = 13, s.right_hip = 17;
  }
  return s;
}

}  // namespace pcmdm::render
