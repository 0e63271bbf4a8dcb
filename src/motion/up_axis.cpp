#include "motion/up_axis.h"

#include <cmath>

namespace pcmdm {

void convert_to_y_up(Skeleton& skeleton, Motion& motion) {
  if (skeleton.up_axis == 1) return;
  // Z-up -> Y-up is a rotation r of the whole world by -90 degrees about X, (x, y, z) -> (x, z, -y).
  // Rotating the root (its global orientation and position) rotates every joint with it; the rest
  // offsets stay as they are (the SMPL rest pose is already Y-up in its model frame).
  const Mat3 r = axis_rotation(0, -M_PI / 2);
  for (int t = 0; t < motion.n_frames; ++t) motion.rotation(t, 0) = matmul(r, motion.rotation(t, 0));
  for (auto& p : motion.root_positions) p = pcmdm::apply(r, p);
  skeleton.up_axis = 1;
}

}  // namespace pcmdm
