#pragma once
// Z-up (SMPL, AMASS) to Y-up (BVH, glTF, viewers).
#include "motion/motion.h"
#include "motion/skeleton.h"

namespace pcmdm {

// Turns a Z-up skeleton and motion into Y-up ones; Y-up input is returned as is.
void convert_to_y_up(Skeleton& skeleton, Motion& motion);

}  // namespace pcmdm
