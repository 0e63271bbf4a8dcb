#include "train/training_set.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "data/windows.h"
#include "motion/features.h"
#include "motion/rotation.h"
#include "train_test_data.h"
#include "util/error.h"

namespace pcmdm {
namespace {

using testing::synthetic_dataset;

TEST(TrainingSet, EveryEpochVisitsEverySampleOnce) {
  Dataset data = synthetic_dataset(3, 3);  // 9 pairs
  TrainingSet set(data, SampleSource::Pairs, 11);
  ASSERT_EQ(set.size(), 9);
  for (int epoch = 0; epoch < 3; ++epoch) {
    std::set<int64_t> seen;
    for (int k = 0; k < 9; ++k) seen.insert(set.item_at(epoch * 9 + k));
    EXPECT_EQ(seen.size(), 9u) << "epoch " << epoch;
  }
  std::vector<int64_t> e0, e1;
  for (int k = 0; k < 9; ++k) e0.push_back(set.item_at(k)), e1.push_back(set.item_at(9 + k));
  EXPECT_NE(e0, e1);  // a fresh order per epoch
  TrainingSet again(data, SampleSource::Pairs, 11);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(again.item_at(9 + k), e1[size_t(k)]);  // a function of (seed, k)
}

TEST(TrainingSet, BalancingDrawsRareTextsMoreOftenAndOffKeepsTheOrder) {
  Dataset data = synthetic_dataset(3, 3);  // 9 pairs: 8 of a common text, 1 of a rare one
  for (Sample& p : data.pairs) p.segments[0].texts[0] = "common";
  data.pairs[4].segments[0].texts[0] = "rare";
  TrainingSet plain(data, SampleSource::Pairs, 11), off(data, SampleSource::Pairs, 11);
  off.balance_texts(0.0);
  for (int k = 0; k < 27; ++k) EXPECT_EQ(off.item_at(k), plain.item_at(k));  // resumed runs keep their order

  auto rare_per_epoch = [](TrainingSet& set, int epoch) {
    int n = 0;
    for (int64_t k = 0; k < set.epoch_size(); ++k) n += set.item_at(epoch * set.epoch_size() + k) == 4;
    return n;
  };
  TrainingSet full(data, SampleSource::Pairs, 11), root(data, SampleSource::Pairs, 11);
  full.balance_texts(1.0);  // the rare text as often as the common one: 8 + 8
  EXPECT_EQ(full.epoch_size(), 16);
  root.balance_texts(0.5);  // round(sqrt(8)) = 3
  EXPECT_EQ(root.epoch_size(), 11);
  for (int epoch = 0; epoch < 3; ++epoch) {
    EXPECT_EQ(rare_per_epoch(full, epoch), 8);
    EXPECT_EQ(rare_per_epoch(root, epoch), 3);
    std::set<int64_t> seen;
    for (int64_t k = 0; k < full.epoch_size(); ++k) seen.insert(full.item_at(epoch * full.epoch_size() + k));
    EXPECT_EQ(seen.size(), 9u);  // every sample still in every epoch
  }
  EXPECT_THROW(full.balance_texts(1.5), Error);
  EXPECT_THROW(full.balance_texts(-0.1), Error);
}

// A sample's segment as a held pose: every frame its first, the root at rest.
void hold_segment(const Dataset& data, Sample& sample, int segment) {
  int first = 0;
  for (int k = 0; k < segment; ++k) first += sample.segments[size_t(k)].n_frames;
  const size_t row = size_t(data.dim);
  for (int t = first; t < first + sample.segments[size_t(segment)].n_frames; ++t) {
    std::copy_n(sample.features.begin() + std::ptrdiff_t(size_t(first) * row), row,
                sample.features.begin() + std::ptrdiff_t(size_t(t) * row));
    sample.features[size_t(t) * row + 1] = sample.features[size_t(t) * row + 2] = 0;  // root velocity
  }
}

TEST(TrainingSet, HeldPosesUnderAnActionsTextAreLeftOutWhenAsked) {
  Dataset data = synthetic_dataset(2, 4);  // two takes of 4 pairs each, every segment moving
  hold_segment(data, data.pairs[1], 1);    // take 0: two pairs with a segment standing still
  hold_segment(data, data.pairs[2], 0);
  TrainingSet set(data, SampleSource::Pairs, 11);
  ASSERT_EQ(set.size(), 8);
  for (int64_t i = 0; i < set.size(); ++i) {
    if (i == 1 || i == 2)
      EXPECT_LT(set.least_sweep_share(i), 1e-6) << i;  // a held segment sweeps nothing
    else
      EXPECT_GT(set.least_sweep_share(i), 0.5) << i;  // the others, about their take's typical sweep
  }
  TrainingSet all(data, SampleSource::Pairs, 11);
  set.leave_out_still(0.0);  // off: the same order as a set never asked
  for (int k = 0; k < 24; ++k) EXPECT_EQ(set.item_at(k), all.item_at(k));
  set.leave_out_still(0.2);
  EXPECT_EQ(set.left_out(), 2);
  EXPECT_EQ(set.epoch_size(), 6);
  const auto by_action = set.left_out_by_action();  // the synthetic texts have no style: each is its action
  ASSERT_EQ(by_action.size(), 2u);
  EXPECT_EQ(by_action.at("move forward"), std::make_pair(int64_t(2), int64_t(4)));
  EXPECT_EQ(by_action.at("move left"), std::make_pair(int64_t(0), int64_t(4)));
  for (int k = 0; k < 3 * 6; ++k) EXPECT_TRUE(set.item_at(k) != 1 && set.item_at(k) != 2) << k;
  set.balance_texts(1.0);  // the balance counts the samples kept: take 0's text 2, take 1's 4
  EXPECT_EQ(set.epoch_size(), 2 * 2 + 4);
  set.leave_out_still(0.0);  // all back, the balance kept: 4 + 4
  EXPECT_EQ(set.left_out(), 0);
  EXPECT_EQ(set.epoch_size(), 8);
  EXPECT_THROW(set.leave_out_still(1.0), Error);
  EXPECT_THROW(set.leave_out_still(-0.1), Error);

  Dataset half_still = synthetic_dataset(1, 2);  // one take, each pair half held: nothing moves enough
  hold_segment(half_still, half_still.pairs[0], 0);
  hold_segment(half_still, half_still.pairs[1], 1);
  TrainingSet none(half_still, SampleSource::Pairs, 11);
  EXPECT_THROW(none.leave_out_still(0.5), Error);
  EXPECT_EQ(none.epoch_size(), 2);  // a refused threshold changes nothing
}

// A pair of `n1` + `n2` frames on the synthetic two-joint skeleton whose body bends forward and
// back once (the root pitches by up to 0.6 rad, a bell around frame `peak`); it ends bent when
// the peak is at the last frame.
Sample bending_pair(const Dataset& data, const std::string& text, int n1, int n2, int peak) {
  Motion m;
  m.fps = data.fps;
  m.resize(n1 + n2, 2);
  for (int t = 0; t < m.n_frames; ++t) {
    const double bend = 0.6 * std::exp(-0.5 * std::pow((t - peak) / 6.0, 2));
    m.rotation(t, 0) = axis_rotation(0, bend);
    m.rotation(t, 1) = identity3();
    m.root_positions[size_t(t)] = {0, 1, 0};
  }
  return make_sample(data.skeleton, m, 0, {{n1, {text}}, {n2, {text}}}, data.feature_options, "take-" + text,
                     Split::Train);
}

TEST(TrainingSet, OneShotActionsAreCutAtTheirPeakAndPairsWithoutAWholeOneLeftOut) {
  Dataset data = synthetic_dataset(1, 1);
  data.max_len = 90;
  data.pairs = {bending_pair(data, "bow", 40, 40, 50),   // stand, bend at 50, stand
                bending_pair(data, "bow", 30, 30, 59),   // still bent at the end: no whole bow
                bending_pair(data, "bow", 20, 25, 30),   // a whole bow too early to cut 20 frames before
                bending_pair(data, "nod", 40, 40, 50)};  // another action keeps its cut
  data.clips.clear();
  compute_normalisation(data);
  TrainingSet set(data, SampleSource::Pairs, 11), never(data, SampleSource::Pairs, 11);
  set.align_one_shot({}, 20);  // off: the cuts and the order of a set never asked
  for (int k = 0; k < 12; ++k) EXPECT_EQ(set.item_at(k), never.item_at(k));

  set.align_one_shot({"bow"}, 20);
  EXPECT_EQ(set.left_out(), 2);
  EXPECT_EQ(set.left_out_by_action().at("bow"), std::make_pair(int64_t(2), int64_t(3)));
  EXPECT_EQ(set.epoch_size(), 2);
  TrainRng rng(0);
  for (int step = 0; step < 6; ++step) {
    const BatchPlan plan = set.plan(step, 1, rng);
    const TrainBatch b = set.materialise(plan, 0, 1);
    const bool bow = b.first.texts[0] == "bow";
    ASSERT_TRUE(bow || b.first.texts[0] == "nod");
    EXPECT_EQ(b.first.lengths[0].item<int64_t>(), bow ? 30 : 40);  // the peak at frame 50 - 20
    EXPECT_EQ(b.second.lengths[0].item<int64_t>(), bow ? 50 : 40);
    // Segment 2 starts at frame 30 of the same features (normalised), not at the prepared cut.
    const Sample& source = data.pairs[bow ? 0 : 3];
    const int n1 = bow ? 30 : 40;
    for (int d : {0, 3, 9})
      EXPECT_NEAR(b.second.x0[0][0][d].item<float>(),
                  (source.frame(n1, data.dim)[d] - data.mean[size_t(d)]) / data.std[size_t(d)], 1e-5);
  }
  EXPECT_EQ(set.min_segment_frames(), 20);

  EXPECT_THROW(set.align_one_shot({"bow"}, 0), Error);
  EXPECT_THROW(set.align_one_shot({"wave"}, 20), Error);  // no such action
  set.align_one_shot({"bow"}, 45);                        // segment 1 would keep 5 frames: every bow out, the nod stays
  EXPECT_EQ(set.left_out(), 3);
  EXPECT_EQ(set.epoch_size(), 1);
  set.align_one_shot({}, 20);  // all back with their own cuts
  EXPECT_EQ(set.left_out(), 0);
  EXPECT_EQ(set.epoch_size(), 4);
  for (int k = 0; k < 12; ++k) EXPECT_EQ(set.item_at(k), never.item_at(k));

  data.pairs = {data.pairs[1]};  // only a bow that never ends: nothing would be left
  compute_normalisation(data);
  TrainingSet none(data, SampleSource::Pairs, 11);
  EXPECT_THROW(none.align_one_shot({"bow"}, 20), Error);
  EXPECT_EQ(none.epoch_size(), 1);  // a refused option changes nothing
}

TEST(TrainingSet, BatchesArePaddedNormalisedSegmentsWithMasks) {
  Dataset data = synthetic_dataset(1, 2);
  TrainingSet set(data, SampleSource::Pairs, 0);
  TrainRng rng(0);
  const TrainBatch b = set.batch(0, 2, rng);
  ASSERT_EQ(b.first.rows(), 2);
  ASSERT_EQ(b.second.rows(), 2);
  EXPECT_TRUE(b.pair_rows.equal(torch::tensor({0, 1}, torch::kInt64)));
  for (int r = 0; r < 2; ++r) {
    const Sample& s = data.pairs[size_t(set.item_at(r))];
    const int n1 = s.segments[0].n_frames, n2 = s.segments[1].n_frames;
    EXPECT_EQ(b.first.lengths[r].item<int64_t>(), n1);
    EXPECT_EQ(b.second.lengths[r].item<int64_t>(), n2);
    EXPECT_EQ(b.first.mask[r].sum().item<int64_t>(), n1);
    // Frame 3, dim 4 of segment 1 and frame 2, dim 7 of segment 2, normalised by hand.
    EXPECT_NEAR(b.first.x0[r][3][4].item<float>(), (s.frame(3, data.dim)[4] - data.mean[4]) / data.std[4], 1e-5);
    EXPECT_NEAR(b.second.x0[r][2][7].item<float>(), (s.frame(n1 + 2, data.dim)[7] - data.mean[7]) / data.std[7], 1e-5);
    if (n1 < b.first.x0.size(1)) {  // padding
      EXPECT_EQ(b.first.x0[r][n1].abs().sum().item<float>(), 0.f);
    }
    EXPECT_TRUE(b.first.texts[size_t(r)] == "move forward" || b.first.texts[size_t(r)] == "forward motion");
  }
}

// A given std (a run's floored one) replaces the data set's; one of another length is refused.
TEST(TrainingSet, AGivenStdNormalisesInsteadOfTheDataSets) {
  Dataset data = synthetic_dataset(1, 2);
  std::vector<float> sd(data.std.size());
  for (size_t d = 0; d < sd.size(); ++d) sd[d] = 0.5f + 0.25f * float(d % 3);
  TrainingSet set(data, SampleSource::Pairs, 0, Split::Train, false, sd);
  TrainRng rng(0);
  const TrainBatch b = set.batch(0, 2, rng);
  for (int r = 0; r < 2; ++r) {
    const Sample& s = data.pairs[size_t(set.item_at(r))];
    for (int d : {0, 4, 7})
      EXPECT_NEAR(b.first.x0[r][3][d].item<float>(), (s.frame(3, data.dim)[d] - data.mean[d]) / sd[size_t(d)], 1e-5);
  }
  EXPECT_THROW(TrainingSet(data, SampleSource::Pairs, 0, Split::Train, false, std::vector<float>(3, 1.f)), Error);
}

TEST(TrainingSet, PhrasingsAreDrawnAtRandom) {
  Dataset data = synthetic_dataset(1, 2);
  TrainingSet set(data, SampleSource::Pairs, 0);
  TrainRng rng(0);
  std::set<std::string> seen;
  for (int step = 0; step < 20; ++step)
    for (const auto& t : set.batch(step, 2, rng).first.texts) seen.insert(t);
  EXPECT_EQ(seen, (std::set<std::string>{"move forward", "forward motion"}));
}

TEST(TrainingSet, ClipsGiveOnlyFirstSegmentsAndBothMixes) {
  Dataset data = synthetic_dataset(2, 2);
  TrainRng rng(0);
  TrainingSet clips(data, SampleSource::Clips, 0);
  EXPECT_EQ(clips.size(), 4);
  EXPECT_EQ(clips.batch(0, 4, rng).second.rows(), 0);
  TrainingSet both(data, SampleSource::Both, 0);
  EXPECT_EQ(both.size(), 8);
  int64_t pairs = 0;
  for (int step = 0; step < 2; ++step) pairs += both.batch(step, 4, rng).second.rows();
  EXPECT_EQ(pairs, 4);  // one epoch of 8 samples holds the 4 pairs
}

// Mirroring adds each sample's mirror image: "wave the left hand" takes become "wave the right
// hand" ones, with the lateral root velocity reversed (normalised, so compared through its sign
// after the mean is put back).
TEST(TrainingSet, MirrorAddsEveryMirrorImageWithItsTextsMirrored) {
  Dataset data = testing::bandai_dataset({"wave-left-hand_normal_001", "walk-turn-left_normal_001"}, 30, 90);
  if (data.name.empty()) GTEST_SKIP() << "../shared not found (set PCMDM_SHARED): no Bandai clips";
  TrainingSet plain(data, SampleSource::Pairs, 3), mirrored(data, SampleSource::Pairs, 3, Split::Train, true);
  ASSERT_EQ(mirrored.size(), 2 * plain.size());
  TrainRng rng(0);
  auto sided = [](const TrainBatch& b, const std::string& side) {
    int n = 0;
    for (const std::string& t : b.first.texts) n += t.find(side) != std::string::npos;
    return n;
  };
  const TrainBatch all_plain = plain.batch(0, int(plain.size()), rng);
  const TrainBatch all_mirrored = mirrored.batch(0, int(mirrored.size()), rng);
  EXPECT_EQ(sided(all_plain, "right"), 0);
  EXPECT_EQ(sided(all_mirrored, "right"), int(plain.size()));
  EXPECT_EQ(sided(all_mirrored, "left"), int(plain.size()));

  // The turn to the left drifts one way sideways, its mirror image the other way: the summed
  // lateral velocity (feature 1) of the mirrored set is about zero, the plain set's is not.
  auto lateral_travel = [&](const TrainBatch& b) {
    const torch::Tensor v = b.first.x0.select(2, 1) * data.std[1] + data.mean[1];
    return (v * b.first.mask.to(torch::kFloat)).sum().item<double>();
  };
  const double plain_travel = lateral_travel(all_plain), mirrored_travel = lateral_travel(all_mirrored);
  EXPECT_GT(std::abs(plain_travel), 0.2) << "metres: the clips should travel sideways";
  EXPECT_LT(std::abs(mirrored_travel), 1e-3 * std::abs(plain_travel));

  Dataset reference = data;
  reference.feature_options.heading = HeadingMode::Reference;
  EXPECT_THROW(TrainingSet(reference, SampleSource::Pairs, 3, Split::Train, true), Error);
}

TEST(TrainingSet, NoTrainSamplesIsAClearError) {
  Dataset data = synthetic_dataset(1, 1);
  for (auto& s : data.pairs) s.split = Split::Test;
  try {
    TrainingSet set(data, SampleSource::Pairs, 0);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no pairs"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pcmdm
