#pragma once
// The train split as the trainer sees it: normalised features ((x - mean) / std), drawn in epochs
// (a fresh permutation per epoch, a pure function of the seed and the epoch, so the order needs no
// saved state), padded into batches with a frame mask. A pair gives both segments; a clip only the
// first. Every sample contributes one phrasing of each segment's text, chosen at random.
#include <torch/torch.h>

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "data/dataset.h"
#include "train/train_config.h"
#include "train/train_rng.h"

namespace pcmdm {

// One segment of every row of a batch, padded to the longest.
struct SegmentBatch {
  torch::Tensor x0;       // [B, T, D] float32, normalised; zeros at padding
  torch::Tensor mask;     // [B, T] bool, true at real frames
  torch::Tensor lengths;  // [B] int64
  std::vector<std::string> texts;
  int64_t rows() const { return x0.defined() ? x0.size(0) : 0; }
};

struct TrainBatch {
  SegmentBatch first;       // every row
  SegmentBatch second;      // the rows that are pairs, in order (may be empty)
  torch::Tensor pair_rows;  // [P] int64: row of `first` for each row of `second`
  TrainBatch to(torch::Device device) const;
};

// What a batch is made of, before any features are copied: the sample and phrasing of every
// row. Data-parallel ranks all draw the plan of the whole (global) batch, so their generators
// stay in step, and each materialises only its own rows.
struct BatchPlan {
  std::vector<int64_t> items;           // per row: index into the training set's items
  std::vector<size_t> phrasing_first;   // per row: which text of segment 1
  std::vector<int64_t> pair_rows;       // the rows that are pairs, in order
  std::vector<size_t> phrasing_second;  // per pair row: which text of segment 2
  int64_t rows() const { return int64_t(items.size()); }
};

class TrainingSet {
 public:
  // The train split of `dataset` under `source` (or another split: validation); BadInput when it
  // holds no sample of that kind. `mirror` adds every sample's left/right mirror image with its
  // texts mirrored (motion/mirror.h); BadInput when the skeleton is not symmetric.
  // `std` (empty: the data set's) is the per-feature deviation the features are divided by.
  TrainingSet(const Dataset& dataset, SampleSource source, uint64_t seed, Split split = Split::Train,
              bool mirror = false, const std::vector<float>& std = {});

  int64_t size() const { return int64_t(items_.size()); }
  // Rare instructions drawn more often: each epoch lists a sample r times, r = round((n_max / n)^alpha)
  // (at least 1), where n is how many samples share its first segment's canonical text and n_max the
  // most any text has. alpha 0 (the default) is one of each; 1 gives every text about the same share.
  void balance_texts(double alpha);
  // Samples with a segment that holds still are left out of every epoch: one whose most-moving
  // joint sweeps (largest_joint_motion, motion/joint_track.h) less than `share` of its take's
  // typical sweep (the upper quartile over every segment cut from that take). Those are the frames before and after the
  // action in its take (standing, then the bow), cut into windows that carry the action's text: they teach that the
  // action need not happen. Relative to the take, so that a style whose whole gesture is small is not
  // read as standing. 0 keeps every sample. BadInput when nothing would be left.
  // Combines with balance_texts (which counts the samples kept).
  void leave_out_still(double share);
  // Pairs of the given actions (action_of their first text, e.g. "bow") are cut again inside their
  // own frames so that the action's settled peak (settled_peak_frame, motion/joint_track.h) falls
  // `lead` frames into segment 2; pairs without one (starting or ending mid-action), or whose
  // segments would leave min_len..max_len, are left out. Cut anywhere in a take, a bow falls at any
  // time of its segment, and a network that returns the mean over when it happens holds a lean;
  // aligned, the mean is a bow. Other pairs and clips keep their cut. Empty: every pair its own cut
  // again. still_below judges the cut as prepared. BadInput for an action no sample has, lead < 1,
  // or nothing left.
  void align_one_shot(const std::set<std::string>& actions, int lead);
  int64_t left_out() const { return size() - kept(); }
  // Per action (action_of the first segment's canonical text): {left out, samples}.
  std::map<std::string, std::pair<int64_t, int64_t>> left_out_by_action() const;
  // Per item: its stillest segment's sweep as a share of its take's typical sweep, at most 1 (1: a
  // take that never moves).
  double least_sweep_share(int64_t item) const { return items_[size_t(item)].least_sweep_share; }
  int64_t epoch_size() const { return int64_t(pool_.size()); }
  int dim() const { return dim_; }
  int min_segment_frames() const { return min_segment_frames_; }

  // Rows step * batch_size .. + batch_size - 1 of the endless epoch-by-epoch stream; phrasings
  // are drawn from `rng`.
  TrainBatch batch(int64_t step, int batch_size, TrainRng& rng);
  // The same in two parts: the plan (all of `rng`'s draws), then the features of rows
  // [row_begin, row_end) of it, padded to the longest of those rows.
  BatchPlan plan(int64_t step, int batch_size, TrainRng& rng);
  TrainBatch materialise(const BatchPlan& plan, int64_t row_begin, int64_t row_end) const;
  // The longest segment 1 / segment 2 of the plan's rows (0 without pairs).
  int64_t longest_first(const BatchPlan& plan) const;
  int64_t longest_second(const BatchPlan& plan) const;
  // The sample at position k of that stream (index into the internal item list).
  int64_t item_at(int64_t k);

 private:
  struct Item {
    std::vector<float> features;  // normalised, sum(n_frames) x dim
    std::vector<Segment> segments;
    double least_sweep_share = 1;  // see least_sweep_share() (a mirror image: its original's)
    int peak = -1;                 // the sample's settled peak frame, -1 none (align_one_shot)
    int cut = 0;                   // segment 1's frames as prepared
    bool unaligned = false;        // left out by align_one_shot
  };
  std::vector<Item> items_;
  int dim_ = 0;
  int min_len_ = 0, max_len_ = 0;
  int min_segment_frames_ = 0;
  uint64_t seed_ = 0;
  int64_t cached_epoch_ = -1;
  double balance_alpha_ = 0.0, still_below_ = 0.0;
  std::vector<int64_t> pool_;  // one epoch's samples before shuffling (indices into items_, repeated)
  std::vector<int64_t> order_;

  void add_mirror_images(const Dataset& dataset);
  bool kept_item(int64_t i) const {
    return items_[size_t(i)].least_sweep_share >= still_below_ && !items_[size_t(i)].unaligned;
  }
  int64_t kept() const;
  void build_pool();
  SegmentBatch pad(const std::vector<const Item*>& rows, const std::vector<size_t>& phrasings, int segment) const;
};

// Every text of every sample (all splits), for the vocabulary of the built-in text encoder.
std::vector<std::string> all_texts(const Dataset& dataset);

}  // namespace pcmdm
