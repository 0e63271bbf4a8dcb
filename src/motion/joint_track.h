#pragma once
// Joint positions in metres, and the body-motion measure on them. Plain C++: the evaluation's
// plausibility tables (eval/metrics.h) and the training set (which can leave out held poses under
// an action's text) measure motion with the same function.
#include <vector>

#include "motion/motion.h"
#include "motion/skeleton.h"

namespace pcmdm {

// Joint positions [n_frames, n_joints, 3], metres (Y up where the caller converted the skeleton).
struct JointTrack {
  int n_frames = 0, n_joints = 0;
  std::vector<double> xyz;
  const double* at(int t, int j) const { return xyz.data() + (size_t(t) * n_joints + j) * 3; }
  double* at(int t, int j) { return xyz.data() + (size_t(t) * n_joints + j) * 3; }
  static JointTrack from_float(const std::vector<float>& values, int n_frames, int n_joints);
};

// Forward kinematics of `motion` on `skeleton`, in metres, in the skeleton's own axes.
JointTrack joint_track(const Skeleton& skeleton, const Motion& motion);

// Body motion inside [first, first + count): every non-root joint's position relative to the root,
// its RMS distance from its own mean over the frames, averaged over the joints (m). A body holding
// one pose scores 0 however far it travels; a bow, a kick or a wave scores what the limbs sweep.
// It catches what the evaluator's R-precision cannot: a frozen pose typical enough to be recognised.
// Invariant to a rotation of the whole track, so the up axis does not matter.
double body_motion(const JointTrack& track, int first, int count);
// The same over the given joints only (none: 0).
double body_motion(const JointTrack& track, int first, int count, const std::vector<int>& joints);
// One joint's term of it: its root-relative position's RMS distance from its mean (m).
double joint_motion(const JointTrack& track, int first, int count, int joint);
// The largest joint_motion over the non-root joints (m): what the most-moving joint sweeps. A hand
// that waves on a still body scores its own sweep, not a twentieth of it; a held pose scores the
// sway of standing (about a centimetre).
double largest_joint_motion(const JointTrack& track, int first, int count);
// An action done once inside [first, first + count) (a bow: stand, bend, stand): the frame, counted
// from `first`, that is farthest from both ends: the largest, over frames, of the smaller of its
// distances to the first and to the last frame's pose (a pose's distance: the largest over the
// non-root joints of the distance between their root-relative positions). -1 unless that depth is
// at least `min_depth` m and the two ends are less than `settle` of it apart: a span that starts or
// ends mid-action, or holds still, has no settled peak. 0.85, measured on Bandai's 30 training pairs
// of "bow": those holding a whole bow have ends 0.06-0.84 of their depth apart (a real bow seldom
// ends in the very pose it started from), those cut mid-bow 1.09-1.7.
int settled_peak_frame(const JointTrack& track, int first, int count, double min_depth = 0.05, double settle = 0.85);

}  // namespace pcmdm
