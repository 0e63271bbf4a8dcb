#include "render/bvh_input.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "io/bvh.h"
#include "motion/motion.h"
#include "util/error.h"

namespace pcmdm::render {

double guess_metres_per_unit(double height_units) {
  // CMU's BVH conversions scale the ASF lengths (inches x 0.45) so that 1 unit = 0.0254 / 0.45 m.
  const double candidates[] = {0.001, 0.01, 0.0254, 0.0254 / 0.45, 1.0};
  if (!(height_units > 0) || !std::isfinite(height_units)) return 0.01;
  double best = 0.01, best_distance = 1e300;
  for (double c : candidates) {
    const double d = std::abs(std::log(height_units * c / 1.7));
    if (d < best_distance) best = c, best_distance = d;
  }
  return best;
}

RenderInput render_input_from_bvh(const std::string& path) {
  BvhReadOptions options;
  options.metres_per_unit = 1.0;
  options.collapse_moving_root = true;  // Bandai's joint_Root, which sometimes carries the travel
  const BvhClip clip = read_bvh(path, options);
  check_input(clip.motion.n_frames >= 1, path, "the BVH file has no frames");
  const auto positions = forward_kinematics(clip.skeleton, clip.motion);
  const int J = clip.skeleton.n_joints(), T = clip.motion.n_frames;

  // Height at frame 0 along the file's up axis (Y in BVH) fixes the unit.
  double lo = 1e300, hi = -1e300;
  for (int j = 0; j < J; ++j) lo = std::min(lo, positions[j][1]), hi = std::max(hi, positions[j][1]);
  const double metres = guess_metres_per_unit(hi - lo);

  RenderInput in;
  in.n_frames = T;
  in.n_joints = J;
  in.fps = clip.motion.fps;
  in.parents = clip.skeleton.parents;
  in.joints.reserve(size_t(T) * J * 3);
  for (const auto& p : positions)
    for (double c : p) in.joints.push_back(float(c * metres));
  in.segments.push_back({std::filesystem::path(path).stem().string(), 0, T});
  char caption[160];
  std::snprintf(caption, sizeof caption, "BVH, %d joints, %.0f fps, 1 unit = %g m", J, in.fps, metres);
  in.caption = caption;
  in.validate(path);
  return in;
}

}  // namespace pcmdm::render
