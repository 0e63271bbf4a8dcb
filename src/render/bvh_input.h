#pragma once
// Any BVH file as something to draw: forward kinematics of the file's own skeleton (Bandai, CMU or
// any layout the BVH reader accepts), bones from the file's hierarchy, the file's frame rate, and
// metres chosen from the figure's size, since BVH files do not say their unit.
#include <string>

#include "render/render_input.h"

namespace pcmdm::render {

// Metres per BVH unit for a figure `height_units` tall at rest: the candidate (millimetres,
// centimetres, inches, CMU's 0.45 / 0.0254 / 100 scaled units, metres) that makes it closest to
// 1.7 m.
double guess_metres_per_unit(double height_units);

// The motion of a .bvh file, labelled with the file's name. Throws BadInput naming the file.
RenderInput render_input_from_bvh(const std::string& path);

}  // namespace pcmdm::render
