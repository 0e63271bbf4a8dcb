#pragma once
// Small data sets and configs for the training tests.
#include <string>
#include <vector>

#include "data/dataset.h"
#include "train/train_config.h"

namespace pcmdm::testing {

// A two-joint skeleton (dim 15) and smooth synthetic motions: `sources` sources, each cut into
// `pairs_per_source` pairs of segments of 16..24 frames and the same number of clips, all in the
// train split; texts "move <word>" / "<word> motion" with one word per source.
Dataset synthetic_dataset(int sources = 3, int pairs_per_source = 2);

// Real Bandai clips (ds2: the given content_style names, e.g. "walk_normal_001"), their first
// `source_frames` frames cut into pairs and clips of 15..max_len frames, with texts from their
// labels; an empty Dataset (name "") when ../shared is absent.
Dataset bandai_dataset(const std::vector<std::string>& clips, int max_len, int source_frames);

// A tiny network: latent 32, 1 layer, FF 64, h = 5, dropout as given; text encoder of width 16.
RunConfig tiny_run_config(double dropout = 0.0);

}  // namespace pcmdm::testing
