#pragma once
// Cutting samples out of a source motion: single-clip windows, adjacent-window pairs, and the
// features of a sample canonicalised as ONE clip by its first frame.
#include <cstdint>
#include <string>
#include <vector>

#include "data/dataset.h"
#include "motion/motion.h"

namespace pcmdm {

struct Window {
  int first = 0;
  int n_frames = 0;
};

// Windows of max_len frames covering a source of n_frames: back to back from frame 0, the last one
// ending at the last frame (it may overlap its neighbour). A source shorter than max_len is one
// window; one shorter than min_len gives none.
std::vector<Window> clip_windows(int n_frames, int min_len, int max_len);

// Pairs of adjacent windows [first, first + n1) [first + n1, first + n1 + n2), each min_len..max_len
// frames, with lengths drawn from a generator seeded by `seed` (deterministic); the next pair starts
// half a pair later, so every part of the source appears at a cut point or inside a window.
struct PairCut {
  int first = 0;
  int n1 = 0, n2 = 0;
};
std::vector<PairCut> pair_cuts(int n_frames, int min_len, int max_len, uint64_t seed);

// 64-bit FNV-1a of a string: stable across runs and platforms (splits, seeds).
uint64_t stable_hash(const std::string& s);

// The sample covering motion frames [first, first + sum(segment n_frames)), features computed on
// that slice as one clip (canonicalised by its first frame) and stored as float32.
Sample make_sample(const Skeleton& skeleton, const Motion& motion, int first, std::vector<Segment> segments,
                   const FeatureOptions& options, const std::string& source, Split split);

// Deterministic, stratified split: items with the same key are ordered by stable_hash(name); a group
// of n >= 5 sends floor(n/10) (at least 1) to val and as many to test, the rest to train. Items of
// smaller groups are pooled by `fallback_key` and split the same way; what is left trains.
struct SplitItem {
  std::string name;
  std::string key;
  std::string fallback_key;
};
std::vector<Split> assign_splits(const std::vector<SplitItem>& items);

}  // namespace pcmdm
