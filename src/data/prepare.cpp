#include "data/prepare.h"

#include "data/windows.h"
#include "util/error.h"

namespace pcmdm {

Dataset prepare_dataset(const std::string& kind, const std::string& root, const PrepareOptions& options) {
  check_input(options.min_len >= 1 && options.max_len >= options.min_len, "--max-len",
              "segment lengths must satisfy 1 <= min_len <= max_len (got " + std::to_string(options.min_len) + ".." +
                  std::to_string(options.max_len) + ")");
  check_input(options.fps > 0 && options.fps <= 1000, "--fps", "frame rate must be in (0, 1000]");
  if (kind == "bandai") return prepare_bandai(root, options);
  if (kind == "babel") return prepare_babel(root, options);
  if (kind == "bvh") return prepare_bvh_folder(root, options);
  fail_input("--dataset", "unknown dataset '" + kind + "' (expected bandai, babel or bvh)");
}

void add_single_action_source(Dataset& ds, const Motion& motion, const std::string& name, Split split,
                              const std::vector<std::string>& texts) {
  ds.sources.push_back({name, split, motion.n_frames});
  for (const Window& w : clip_windows(motion.n_frames, ds.min_len, ds.max_len))
    ds.clips.push_back(make_sample(ds.skeleton, motion, w.first, {{w.n_frames, texts}}, ds.feature_options, name, split));
  for (const PairCut& c : pair_cuts(motion.n_frames, ds.min_len, ds.max_len, stable_hash(name)))
    ds.pairs.push_back(
        make_sample(ds.skeleton, motion, c.first, {{c.n1, texts}, {c.n2, texts}}, ds.feature_options, name, split));
}

std::vector<size_t> spread_subset(size_t n, int limit) {
  std::vector<size_t> out;
  if (limit <= 0 || size_t(limit) >= n) {
    for (size_t i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  for (int k = 0; k < limit; ++k) out.push_back(size_t(k) * n / size_t(limit));
  return out;
}

}  // namespace pcmdm
