#pragma once
// The render module's front door: read an OUT_DIR (or a bare joints.npy) and write its pictures.
#include <string>

#include "render/render_input.h"
#include "render/render_motion.h"

namespace pcmdm::render {

// `path` is an OUT_DIR of `pcmdm generate` (joints.npy + segments.json), a joints.npy file
// (with a segments.json beside it when there is one), or a .bvh file (render/bvh_input.h). The
// skeleton's parents come from segments.json's "parents" or the BVH hierarchy, else from the joint
// count (22 = SMPL body, 21 = Bandai).
RenderInput load_render_input(const std::string& path);
bool is_bvh_path(const std::string& path);
// The folder pictures of `path` go to by default: the OUT_DIR itself, the joints.npy's folder, or
// for a BVH file the current folder (data folders are often read-only).
std::string default_output_dir(const std::string& path);
// Their base name: "motion", or a BVH file's stem ("walk_001" -> walk_001.png, walk_001.gif).
std::string default_output_name(const std::string& path);
// motion.png, motion.gif (and motion.mp4 with ffmpeg) inside out_dir, from its joints.npy.
RenderReport render_generation_outputs(const std::string& out_dir, const RenderOptions& opt = {});

}  // namespace pcmdm::render

namespace pcmdm {
using render::render_generation_outputs;
}
