#include "data/prepare.h"

#include <set>

#include "data/windows.h"
#include "util/error.h"

namespace pcmdm {

Dataset empty_dataset(const std::string& name, const PrepareOptions& options, const FeatureOptions& features,
                      Split eval_split) {
  Dataset ds;
  ds.name = name;
  ds.fps = options.fps;
  ds.min_len = options.min_len;
  ds.max_len = options.max_len;
  ds.feature_options = features;
  ds.eval_split = eval_split;
  return ds;
}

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

Dataset merge_datasets(std::vector<Dataset> parts, const std::vector<std::string>& roots) {
  if (parts.empty() || parts.size() != roots.size()) fail_internal("merge_datasets: one root per part");
  if (parts.size() == 1) return std::move(parts.front());
  Dataset out = std::move(parts.front());
  std::set<std::string> names;
  for (const Source& s : out.sources) names.insert(s.name);
  for (size_t k = 1; k < parts.size(); ++k) {
    Dataset& p = parts[k];
    const std::string& where = roots[k];
    check_input(p.name == out.name, where, "is a " + p.name + " data set, the first root a " + out.name + " one");
    check_input(p.skeleton.names == out.skeleton.names && p.skeleton.parents == out.skeleton.parents, where,
                "its skeleton differs from the first root's (" + roots[0] + ")");
    check_input(p.fps == out.fps && p.min_len == out.min_len && p.max_len == out.max_len && p.dim == out.dim, where,
                "frame rate or segment lengths differ from the first root's");
    for (const Source& s : p.sources)
      check_input(names.insert(s.name).second, where,
                  "source '" + s.name + "' is also in an earlier root (the same take twice?)");
    auto append = [](auto& to, auto& from) {
      to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
    };
    append(out.sources, p.sources);
    append(out.clips, p.clips);
    append(out.pairs, p.pairs);
    append(out.warnings, p.warnings);
  }
  compute_normalisation(out);
  return out;
}

void add_single_action_source(Dataset& ds, const Motion& motion, const std::string& name, Split split,
                              const std::vector<std::string>& texts) {
  ds.sources.push_back({name, split, motion.n_frames});
  for (const Window& w : clip_windows(motion.n_frames, ds.min_len, ds.max_len))
    ds.clips.push_back(
        make_sample(ds.skeleton, motion, w.first, {{w.n_frames, texts}}, ds.feature_options, name, split));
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
