#pragma once
// Every file a decoded motion is written as, in one place: generate writes them all into its
// output folder, serve answers one of them as a download. A new format is a writer here and one
// row in motion_formats() (docs/ARCHITECTURE.md, "Add an export format").
#include <string>
#include <vector>

#include "export/decoded_motion.h"

namespace pcmdm {

struct MotionFormat {
  std::string file;                                    // "motion.bvh"
  std::string name;                                    // "bvh": serve's ?format= / "format"
  std::string content_type;                            // for HTTP downloads
  std::string (*format)(const DecodedMotion& motion);  // the file's bytes
};

// joints.npy, features.npy, motion.bvh, motion.glb.
const std::vector<MotionFormat>& motion_formats();
// The format called `name`; BadInput naming `where` and the choices otherwise.
const MotionFormat& motion_format(const std::string& name, const std::string& where);

// Writes every motion_formats() file into out_dir (created if missing), each atomically.
void write_motion_files(const std::string& out_dir, const DecodedMotion& motion);

}  // namespace pcmdm
