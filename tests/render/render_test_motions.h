#pragma once
// Small synthetic motions for the render tests.
#include <cmath>
#include <vector>

#include "render/render_input.h"

namespace pcmdm::render::testing {

// A 5-joint "plus" figure (no known skeleton: all joints drawn in the plain segment colour):
// hip at height 1, head 0.6 above, two hands, one foot on the floor, moving `speed` m/frame in x.
inline RenderInput plus_figure(int frames, double speed, double fps = 30.0) {
  RenderInput in;
  in.n_frames = frames, in.n_joints = 5, in.fps = fps;
  in.parents = {-1, 0, 0, 0, 0};
  const double offs[5][3] = {{0, 1, 0}, {0, 1.6, 0}, {-0.4, 1.2, 0}, {0.4, 1.2, 0}, {0, 0, 0}};
  for (int t = 0; t < frames; ++t)
    for (auto& o : offs) {
      in.joints.push_back(float(o[0] + speed * t));
      in.joints.push_back(float(o[1]));
      in.joints.push_back(float(o[2]));
    }
  return in;
}

}  // namespace pcmdm::render::testing
