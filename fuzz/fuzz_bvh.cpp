// parse_bvh, then the writer on whatever parsed, then the reader again on what the writer wrote.
#include "fuzz_input.h"
#include "io/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return pcmdm::fuzz::run(data, size, [](const std::string& bytes) {
    const pcmdm::BvhClip clip = pcmdm::parse_bvh(bytes, "fuzz.bvh");
    pcmdm::BvhReadOptions moving;
    moving.collapse_moving_root = true;
    pcmdm::parse_bvh(bytes, "fuzz.bvh", moving);
    const std::string written = pcmdm::format_bvh(clip.skeleton, clip.motion);
    const pcmdm::BvhClip again = pcmdm::parse_bvh(written, "fuzz.bvh (written)", {0.01, false, false});
    if (again.motion.n_frames != clip.motion.n_frames || again.skeleton.n_joints() != clip.skeleton.n_joints())
      pcmdm::fuzz::finding("a written BVH reads back with other frame or joint counts");
  });
}
