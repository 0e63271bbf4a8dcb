#pragma once
// Left/right mirroring of canonical motion features, for data augmentation: a take of "walk to the
// left" mirrored is a take of "walk to the right" (HumanML3D mirrors its clips the same way).
//
// The mirror M negates the ground axis across the canonical forward direction. Joint j maps to
// its partner j' (Hand_L <-> Hand_R; a joint on the centre line is its own partner), and its world
// rotation G_j to G'_j' = M G_j K_j, where K_j is the reflection of j's own frame that the mirror
// induces. So the local rotation of the mirrored motion is
//     L'_j' = K_p^T L_j K_j        (p the parent of j; the root: L'_0 = M L_0 K_0)
// and the root velocity's lateral component changes sign. K_j is a signed axis permutation; BVH
// skeletons such as Bandai's give every side its own local axes (the left upper arm's bone runs
// along +X, the right one's along -X), so K_j is found from real poses (see MirrorFinder) and
// checked against the rest offsets: offset(c') = K_p^T offset(c) for every child c of p.
#include <string>
#include <vector>

#include "motion/rotation.h"
#include "motion/skeleton.h"

namespace pcmdm {

struct Mirror {
  std::vector<int> partner;      // per joint: its mirror joint (itself on the centre line)
  std::vector<int> parents;      // the skeleton's
  std::vector<Mat3> reflection;  // per joint: K_j (determinant -1, K_j' = K_j^T)
  Mat3 world;                    // M: negates the lateral ground axis
  int lateral_velocity = 1;      // the feature index (1 or 2) of the lateral root velocity
};

// Joint partners by name: Left/Right, left/right, _L/_R, .L/.R, L_/R_, l_/r_, and a leading
// L/R before a capital (LHipJoint). BadInput naming `where` when a sided joint has no partner or
// the partners' parents are not partners.
std::vector<int> mirror_partners(const Skeleton& skeleton, const std::string& where);

// Chooses each K_j among the signed axis permutations of determinant -1: one that maps the rest
// offsets below j onto those below j' (within 2 % of each bone), and of those the one that best
// maps j's mean local rotation over real frames onto j''s (the roll about a bone, which offsets
// cannot tell). Frames are canonical clips' features, not normalised (a Dataset's samples).
class MirrorFinder {
 public:
  MirrorFinder(const Skeleton& skeleton, const std::string& where);
  // `n_frames` rows of 3 + 6J features; every `stride`-th frame is used.
  void add(const float* rows, int n_frames, int stride = 1);
  // BadInput when no frame was added, or when no K_j mirrors the rest offsets (the skeleton is
  // not left/right symmetric within 2 % of each bone).
  Mirror build() const;

 private:
  Skeleton skeleton_;
  std::string where_;
  std::vector<int> partner_;
  Mat3 world_;
  int lateral_velocity_ = 1;
  std::vector<Mat3> sums_;  // per joint: the sum of its local rotation over the frames added
  int64_t frames_ = 0;
};

// One frame (3 + 6J values, not normalised) mirrored into `out` (may not alias `in`).
void mirror_frame(const Mirror& mirror, const float* in, float* out);

// "walk to the left" -> "walk to the right": the words left/right (any case) swap, as do
// leftward(s)/rightward(s) and clockwise/counterclockwise (also counter-clockwise, anticlockwise).
std::string mirror_text(const std::string& text);

}  // namespace pcmdm
