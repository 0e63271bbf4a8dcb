#include "export/motion_files.h"

#include "io/bvh.h"
#include "io/gltf.h"
#include "io/npy.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {

namespace {

std::string joints_npy(const DecodedMotion& m) {
  return serialize_npy(NpyArray::from_float(m.joints, {m.motion.n_frames, m.motion.n_joints, 3}));
}

std::string features_npy(const DecodedMotion& m) {
  const std::vector<float> f(m.features.values.begin(), m.features.values.end());
  return serialize_npy(NpyArray::from_float(f, {m.motion.n_frames, m.features.dim}));
}

std::string bvh(const DecodedMotion& m) { return format_bvh(m.skeleton, m.motion); }
std::string glb(const DecodedMotion& m) { return format_glb(m.skeleton, m.motion); }

}  // namespace

const std::vector<MotionFormat>& motion_formats() {
  static const std::vector<MotionFormat> formats = {
      {"joints.npy", "joints", "application/octet-stream", joints_npy},
      {"features.npy", "features", "application/octet-stream", features_npy},
      {"motion.bvh", "bvh", "text/plain", bvh},
      {"motion.glb", "glb", "model/gltf-binary", glb},
  };
  return formats;
}

const MotionFormat& motion_format(const std::string& name, const std::string& where) {
  std::string names;
  for (const MotionFormat& f : motion_formats()) {
    if (f.name == name) return f;
    names += (names.empty() ? "" : ", ") + f.name;
  }
  fail_input(where, "unknown format '" + name + "' (expected " + names + ")");
}

void write_motion_files(const std::string& out_dir, const DecodedMotion& motion) {
  make_directories(out_dir);
  for (const MotionFormat& f : motion_formats()) write_file_atomic(out_dir + "/" + f.file, f.format(motion));
}

}  // namespace pcmdm
