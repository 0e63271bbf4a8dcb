#pragma once
// The 3 + 6J motion features of the paper (d = 135 for 22 joints):
//   [root height (1), root planar velocity (2), 6D rotation of every joint incl. the root (6J)]
// with heading canonicalisation by frame 0, and the exact inverse. Plain C++, double precision.
#include <vector>

#include "motion/motion.h"
#include "motion/skeleton.h"

namespace pcmdm {

enum class HeadingMode {
  Reference,  // the authors' SMPL heading: the up component of frame 0's root axis-angle
  Robust,     // the body's forward vector projected on the ground plane (any skeleton)
  None,       // no canonicalisation
};

struct FeatureOptions {
  HeadingMode heading = HeadingMode::Robust;
  bool add_quarter_turn = false;  // the reference's fixed +90 degrees about the up axis (SMPL)
  static FeatureOptions smpl_reference() { return {HeadingMode::Reference, true}; }
};

int feature_dim(int n_joints);  // 3 + 6J

// Row-major T x (3 + 6J). Root height and velocity are in metres (skeleton unit converted).
struct Features {
  int n_frames = 0;
  int dim = 0;
  std::vector<double> values;
  double* row(int t) { return values.data() + size_t(t) * dim; }
  const double* row(int t) const { return values.data() + size_t(t) * dim; }
};

// The heading rotation (about the up axis) that canonicalisation removes, for frame 0.
Mat3 canonical_heading(const Skeleton& skeleton, const Motion& motion, const FeatureOptions& opt);

Features motion_to_features(const Skeleton& skeleton, const Motion& motion, const FeatureOptions& opt);

// The inverse: cumulative planar velocity (starting at 0), root height back in, 6D -> matrices.
// The result stays in the canonical frame (as the reference's inverse does).
Motion features_to_motion(const Skeleton& skeleton, const Features& features, double fps);

// Split a stream canonicalised as one clip at the given frame counts (later segments keep
// the first segment's frame and their real velocity at their first frame).
std::vector<Features> split_features(const Features& features, const std::vector<int>& n_frames);

}  // namespace pcmdm
