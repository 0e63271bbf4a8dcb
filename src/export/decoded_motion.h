#pragma once
// Features in, everything an output needs out: the one decode that generate, serve and eval share.
// Unnormalised features -> motion (features_to_motion) -> Y-up -> forward kinematics in metres.
// Plain C++: the unnormalising of a tensor canvas is MotionModel::unnormalize.
#include <vector>

#include "motion/features.h"
#include "motion/motion.h"
#include "motion/skeleton.h"

namespace pcmdm {

struct DecodedMotion {
  double fps = 30;
  Features features;          // unnormalised, [T, D]
  Skeleton skeleton;          // Y-up, in the skeleton's unit
  Motion motion;              // on `skeleton`
  std::vector<float> joints;  // [T, J, 3], metres, Y-up
};

// `skeleton` is the model's (either up axis); a stream is decoded as one clip, so features
// appended later continue the same trajectory.
DecodedMotion decode_features(const Skeleton& skeleton, Features features, double fps);

}  // namespace pcmdm
