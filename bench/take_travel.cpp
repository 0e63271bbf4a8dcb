// Where real takes walk: the root's travel over the first 4 s (120 frames at 30 fps, or the whole
// take if shorter) of each BVH file, in the canonical frame the model trains in (+x the body's
// left at frame 0, z forward), and the mean. The "Real takes" row of docs/TRAINING.md "Session 11":
//   build/pcmdm_take_travel ../shared/data/bandai/ds1/data/dataset-1_walk-left_*.bvh
#include <algorithm>
#include <cstdio>
#include <exception>

#include "io/bvh.h"
#include "motion/features.h"

int main(int argc, char** argv) {
  using namespace pcmdm;
  if (argc < 2) {
    std::fprintf(stderr, "usage: pcmdm_take_travel TAKE.bvh...\n");
    return 2;
  }
  try {
    double sum_x = 0, sum_z = 0;
    for (int i = 1; i < argc; ++i) {
      BvhReadOptions opt;
      opt.collapse_moving_root = true;  // as prepare reads Bandai
      const BvhClip clip = read_bvh(argv[i], opt);
      const Features f = motion_to_features(clip.skeleton, clip.motion, FeatureOptions{HeadingMode::Robust, false});
      const Motion m = features_to_motion(clip.skeleton, f, clip.motion.fps);
      const int last = std::min(m.n_frames - 1, 120);
      const double x = (m.root_positions[last][0] - m.root_positions[0][0]) * clip.skeleton.metres_per_unit;
      const double z = (m.root_positions[last][2] - m.root_positions[0][2]) * clip.skeleton.metres_per_unit;
      std::printf("%-60s x %+.2f m  forward %+.2f m\n", argv[i], x, z);
      sum_x += x, sum_z += z;
    }
    std::printf("mean of %d takes: x %+.2f m  forward %+.2f m\n", argc - 1, sum_x / (argc - 1), sum_z / (argc - 1));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
