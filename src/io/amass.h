#pragma once
// AMASS motions (.npz: "poses" T x 156 SMPL-H axis-angle, or T x 66+; "trans" T x 3; the frame
// rate as "mocap_framerate" or "mocap_frame_rate"). The body is the first 22 joints; the rest
// (hands) is dropped. Plain C++ (no LibTorch).
#include <map>
#include <string>

#include "io/npy.h"
#include "motion/motion.h"
#include "motion/skeleton.h"

namespace pcmdm {

struct AmassMotion {
  Skeleton skeleton;      // Skeleton::smpl_neutral()
  Motion motion;          // local rotations of the 22 body joints, root position = trans (metres, Z up)
  double source_fps = 0;  // the file's frame rate
};

// target_fps > 0 resamples (AMASS is mostly 120 fps; 30 gives frames[::4]); 0 keeps the source rate.
AmassMotion parse_amass(const std::map<std::string, NpyArray>& arrays, const std::string& where,
                        double target_fps = 30);
AmassMotion read_amass(const std::string& path, double target_fps = 30);

}  // namespace pcmdm
