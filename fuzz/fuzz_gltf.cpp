// parse_glb; then the writer on a Skeleton + Motion rebuilt from what parsed, and the reader again
// on what it wrote: the same joints, parents, rest translations and frames, rotations and root
// translations to float precision. The writer refusing what the reader accepted is a finding.
#include <cmath>

#include "fuzz_input.h"
#include "io/gltf.h"

namespace {

using namespace pcmdm;

void check_same(const GlbContents& a, const GlbContents& b) {
  if (a.names != b.names || a.parents != b.parents || a.n_frames() != b.n_frames())
    fuzz::finding("a written glTF reads back with other joints or frame counts");
  for (size_t j = 0; j < a.rest_translations.size(); ++j)
    for (int k = 0; k < 3; ++k)
      if (a.rest_translations[j][k] != b.rest_translations[j][k] && j > 0)
        fuzz::finding("a written glTF reads back with other rest translations");
  for (size_t t = 0; t < a.root_translations.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (std::abs(a.root_translations[t][k] - b.root_translations[t][k]) >
          1e-6 * (1 + std::abs(a.root_translations[t][k])))
        fuzz::finding("a written glTF reads back with other root translations");
  for (size_t i = 0; i < a.rotations.size(); ++i) {
    double plus = 0, minus = 0;
    for (int k = 0; k < 4; ++k) {
      plus = std::max(plus, std::abs(a.rotations[i][k] - b.rotations[i][k]));
      minus = std::max(minus, std::abs(a.rotations[i][k] + b.rotations[i][k]));
    }
    if (std::min(plus, minus) > 1e-5) fuzz::finding("a written glTF reads back with other rotations");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz::run(data, size, [](const std::string& bytes) {
    const GlbContents read = parse_glb(bytes, "fuzz.glb");
    Skeleton skeleton;
    skeleton.names = read.names;
    skeleton.parents = read.parents;
    skeleton.offsets = read.rest_translations;
    Motion motion;
    motion.fps = 30;  // the times are not kept: the writer puts frame i at i / 30
    motion.resize(read.n_frames(), read.n_joints());
    for (size_t i = 0; i < read.rotations.size(); ++i) motion.rotations[i] = quaternion_to_matrix(read.rotations[i]);
    motion.root_positions = read.root_translations;
    GlbContents again;
    try {
      again = parse_glb(format_glb(skeleton, motion), "fuzz.glb (written)");
    } catch (const Error& e) {
      fuzz::finding(std::string("the writer or reader refuses what the reader accepted: ") + e.what());
    }
    check_same(read, again);
  });
}
