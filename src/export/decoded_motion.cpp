#include "export/decoded_motion.h"

#include "motion/up_axis.h"

namespace pcmdm {

DecodedMotion decode_features(const Skeleton& skeleton, Features features, double fps) {
  DecodedMotion d;
  d.fps = fps;
  d.features = std::move(features);
  d.skeleton = skeleton;
  d.motion = features_to_motion(skeleton, d.features, fps);
  convert_to_y_up(d.skeleton, d.motion);
  const std::vector<Vec3> positions = forward_kinematics(d.skeleton, d.motion);
  d.joints.reserve(positions.size() * 3);
  for (const Vec3& p : positions)
    for (double c : p) d.joints.push_back(float(c * d.skeleton.metres_per_unit));
  return d;
}

}  // namespace pcmdm
