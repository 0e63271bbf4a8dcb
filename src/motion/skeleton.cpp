#include "motion/skeleton.h"

#include <cmath>
#include <set>

#include "util/error.h"

namespace pcmdm {

int Skeleton::index_of(const std::string& name) const {
  for (int j = 0; j < n_joints(); ++j)
    if (names[j] == name) return j;
  return -1;
}

void Skeleton::validate(const std::string& where) const {
  const size_t n = names.size();
  check_input(n > 0, where, "skeleton has no joints");
  check_input(parents.size() == n && offsets.size() == n, where,
              "skeleton has " + std::to_string(n) + " names but " + std::to_string(parents.size()) + " parents and " +
                  std::to_string(offsets.size()) + " offsets");
  check_input(end_sites.size() == has_end_site.size() && (end_sites.empty() || end_sites.size() == n), where,
              "skeleton end sites do not match its joints");
  check_input(parents[0] == -1, where, "the first joint '" + names[0] + "' must be the root (parent -1)");
  std::set<std::string> seen;
  for (size_t j = 0; j < n; ++j) {
    check_input(seen.insert(names[j]).second, where, "joint name '" + names[j] + "' appears twice");
    if (j == 0) continue;
    check_input(
        parents[j] >= 0 && size_t(parents[j]) < j, where,
        "joint '" + names[j] + "' has parent " + std::to_string(parents[j]) + ", which does not come before it");
  }
  check_input(up_axis == 1 || up_axis == 2, where, "up axis must be Y (1) or Z (2)");
  check_input(metres_per_unit > 0 && std::isfinite(metres_per_unit), where, "metres per unit must be positive");
}

// The neutral SMPL body, without the licensed SMPL model files (see docs/SKELETON.md).
//
// Offsets are expressed in the SMPL model frame (Y up, the body facing +Z, its left along +X),
// because that is the frame the AMASS root orientation maps from: AMASS's global orientation already
// contains the quarter turn that stands the body up in its Z-up world. `up_axis` = Z describes that
// world (translations, heading), not the offsets.
//
// Each offset = unit direction * length:
// - direction: the parent-to-child difference of the neutral SMPL template's joint locations in
//   its T-pose, rounded to millimetres and mirrored so that left and right are exact mirror images
//   (x negated). These are approximate, commonly quoted values, not read from the model files.
// - length: the median over the 170 frames of |joint - parent| in the real HumanML3D clip
//   new_joints_012314.npy (SMPL joints of a real subject; the lengths vary by < 2 micrometres over
//   the clip), with each left/right pair set to the mean of its two medians (the clip's left and
//   right bones differ by up to 8.6 mm). tests/motion/skeleton_test.cpp recomputes these from the
//   clip.
Skeleton Skeleton::smpl_neutral() {
  struct Bone {
    const char* name;
    int parent;
    Vec3 direction;
    double length;
  };
  static const Bone bones[] = {
      {"pelvis", -1, {0, 0, 0}, 0.0},
      {"left_hip", 0, {0.0686, -0.0911, -0.0056}, 0.1064785},
      {"right_hip", 0, {-0.0686, -0.0911, -0.0056}, 0.1064785},
      {"spine1", 0, {0.0, 0.1144, -0.0269}, 0.131568},
      {"left_knee", 1, {0.0362, -0.3659, 0.0133}, 0.3919055},
      {"right_knee", 2, {-0.0362, -0.3659, 0.0133}, 0.3919055},
      {"spine2", 3, {0.0, 0.1286, 0.0254}, 0.143190},
      {"left_ankle", 4, {-0.0147, -0.4160, -0.0560}, 0.429038},
      {"right_ankle", 5, {0.0147, -0.4160, -0.0560}, 0.429038},
      {"spine3", 6, {0.0, 0.0541, 0.0015}, 0.057365},
      {"left_foot", 7, {0.0273, -0.0586, 0.1229}, 0.1464005},
      {"right_foot", 8, {-0.0273, -0.0586, 0.1229}, 0.1464005},
      {"neck", 9, {0.0, 0.2140, -0.0450}, 0.219360},
      {"left_collar", 9, {0.0750, 0.1220, -0.0270}, 0.140435},
      {"right_collar", 9, {-0.0750, 0.1220, -0.0270}, 0.140435},
      {"head", 12, {0.0, 0.0660, 0.0520}, 0.103039},
      {"left_shoulder", 13, {0.0915, 0.0350, -0.0166}, 0.127299},
      {"right_shoulder", 14, {-0.0915, 0.0350, -0.0166}, 0.127299},
      {"left_elbow", 16, {0.2586, -0.0195, -0.0244}, 0.259966},
      {"right_elbow", 17, {-0.2586, -0.0195, -0.0244}, 0.259966},
      {"left_wrist", 18, {0.2511, 0.0081, -0.0032}, 0.267944},
      {"right_wrist", 19, {-0.2511, 0.0081, -0.0032}, 0.267944},
  };
  Skeleton s;
  for (const Bone& b : bones) {
    s.names.push_back(b.name);
    s.parents.push_back(b.parent);
    const double n = norm(b.direction);
    s.offsets.push_back(n > 0 ? scale(b.direction, b.length / n) : Vec3{0, 0, 0});
    s.end_sites.push_back({0, 0, 0});
    s.has_end_site.push_back(false);
  }
  s.up_axis = 2;
  s.metres_per_unit = 1.0;
  return s;
}

}  // namespace pcmdm
