#pragma once
// Building a Dataset from raw data (what `pcmdm prepare` runs):
//   bandai: the Bandai Namco Research Motion dataset (ds1/ and ds2/ under the root)
//   babel:  BABEL train.json / val.json with the AMASS .npz files they reference (feat_p)
//   bvh:    any folder of BVH files with texts from a TSV or <stem>.txt files
// Inputs that cannot be used (a clip without its .json, a missing .npz) are skipped and listed in
// Dataset::warnings; inputs that make the whole dataset wrong (no data, mixed skeletons) throw.
#include <cstdint>
#include <functional>
#include <string>

#include "data/dataset.h"

namespace pcmdm {

struct PrepareOptions {
  double fps = 30.0;  // everything is resampled to this rate
  int min_len = 15;   // frames per segment
  int max_len = 90;
  int limit = 0;       // > 0: only about this many sources, spread evenly over the sorted list (quick looks, tests)
  std::string labels;  // bvh: a TSV of "<stem>\t<text>" lines (else <stem>.txt beside each file)
  double bvh_metres_per_unit = 0.01;                          // bvh: the files' unit (centimetres by default)
  std::function<void(int64_t done, int64_t total)> progress;  // called after each source
};

// A data set with no sources yet: its name, the options' rate and segment lengths, how its
// features are canonicalised and which split `pcmdm eval` uses.
Dataset empty_dataset(const std::string& name, const PrepareOptions& options, const FeatureOptions& features,
                      Split eval_split);

Dataset prepare_bandai(const std::string& root, const PrepareOptions& options);
Dataset prepare_babel(const std::string& root, const PrepareOptions& options);
Dataset prepare_bvh_folder(const std::string& root, const PrepareOptions& options);

// `kind` is "bandai", "babel" or "bvh".
Dataset prepare_dataset(const std::string& kind, const std::string& root, const PrepareOptions& options);

// One data set from several roots of the same kind (`pcmdm prepare --root A --root B`), each
// prepared on its own and then joined. Each root keeps the split it has alone, so adding a root
// never moves an existing clip between train, val and test. The roots must share the skeleton,
// frame rate and segment lengths; a source name found in two roots (the same take twice) is refused.
// The normalisation is recomputed over the joined train split.
Dataset merge_datasets(std::vector<Dataset> parts, const std::vector<std::string>& roots);

// Shared by the single-action datasets (Bandai, BVH folders): the source's clip windows and its
// adjacent-window pairs, all with the source's texts, added to `dataset` (skeleton and options
// already set; `motion` already at dataset.fps).
void add_single_action_source(Dataset& dataset, const Motion& motion, const std::string& name, Split split,
                              const std::vector<std::string>& texts);

// Indices of about `limit` items spread evenly over n (all of them when limit <= 0 or >= n).
std::vector<size_t> spread_subset(size_t n, int limit);

}  // namespace pcmdm
