#include "data/windows.h"

#include <gtest/gtest.h>

#include <map>

namespace pcmdm {
namespace {

TEST(Windows, ClipWindowsCoverTheSourceWithMaxLenWindows) {
  EXPECT_TRUE(clip_windows(14, 15, 90).empty());
  auto one = clip_windows(40, 15, 90);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].first, 0);
  EXPECT_EQ(one[0].n_frames, 40);
  auto w = clip_windows(200, 15, 90);  // 0..90, 90..180, and 110..200 for the tail
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[1].first, 90);
  EXPECT_EQ(w[2].first, 110);
  for (auto x : w) EXPECT_EQ(x.n_frames, 90);
  EXPECT_EQ(clip_windows(180, 15, 90).size(), 2u);
}

TEST(Windows, PairCutsAreAdjacentInRangeAndDeterministic) {
  for (int n : {30, 31, 100, 457, 2000}) {
    const auto cuts = pair_cuts(n, 15, 90, 42);
    EXPECT_EQ(cuts.size() == 0, false) << n;
    int prev_first = -1;
    for (const PairCut& c : cuts) {
      EXPECT_GE(c.n1, 15);
      EXPECT_LE(c.n1, 90);
      EXPECT_GE(c.n2, 15);
      EXPECT_LE(c.n2, 90);
      EXPECT_LE(c.first + c.n1 + c.n2, n);
      EXPECT_GT(c.first, prev_first);
      prev_first = c.first;
    }
    const auto again = pair_cuts(n, 15, 90, 42);
    ASSERT_EQ(again.size(), cuts.size());
    for (size_t i = 0; i < cuts.size(); ++i) EXPECT_EQ(again[i].n1, cuts[i].n1);
  }
  EXPECT_TRUE(pair_cuts(29, 15, 90, 1).empty());
  const auto exact = pair_cuts(30, 15, 90, 7);
  ASSERT_EQ(exact.size(), 1u);
  EXPECT_EQ(exact[0].n1, 15);
  EXPECT_EQ(exact[0].n2, 15);
  // A long source gets several cut points, about one per half pair (<= 90 frames apart).
  EXPECT_GE(pair_cuts(2000, 15, 90, 3).size(), 2000u / 90);
}

TEST(Windows, StableHashIsFnv1a) {
  EXPECT_EQ(stable_hash(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(stable_hash("a"), 0xaf63dc4c8601ec8cull);
}

TEST(Windows, SplitsAreStratifiedAndDeterministic) {
  std::vector<SplitItem> items;
  for (int i = 0; i < 30; ++i) items.push_back({"walk_" + std::to_string(i), "walk|happy", "walk"});
  for (int i = 0; i < 3; ++i) items.push_back({"run_sad_" + std::to_string(i), "run|sad", "run"});
  for (int i = 0; i < 3; ++i) items.push_back({"run_old_" + std::to_string(i), "run|old", "run"});
  for (int i = 0; i < 2; ++i) items.push_back({"kick_" + std::to_string(i), "kick|normal", "kick"});
  const auto splits = assign_splits(items);
  std::map<std::string, std::map<Split, int>> count;
  for (size_t i = 0; i < items.size(); ++i) count[items[i].fallback_key][splits[i]]++;
  EXPECT_EQ(count["walk"][Split::Val], 3);  // 30 -> 24 / 3 / 3
  EXPECT_EQ(count["walk"][Split::Test], 3);
  EXPECT_EQ(count["run"][Split::Val], 1);  // two groups of 3 pooled into 6 -> 4 / 1 / 1
  EXPECT_EQ(count["run"][Split::Test], 1);
  EXPECT_EQ(count["kick"][Split::Train], 2);  // too few to hold any out
  EXPECT_EQ(assign_splits(items), splits);
}

}  // namespace
}  // namespace pcmdm
