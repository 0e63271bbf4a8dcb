#include "data/bandai_text.h"

#include <gtest/gtest.h>

namespace pcmdm {
namespace {

using Texts = std::vector<std::string>;

TEST(BandaiText, ContentAndStyleGiveSeveralNaturalPhrasings) {
  EXPECT_EQ(bandai_texts("dataset-2_wave-left-hand", "dataset-2_elderly"),
            (Texts{"wave the left hand, elderly", "an elderly person waves the left hand",
                   "wave the left hand like an elderly person", "wave the left hand", "wave left hand, elderly"}));
}

TEST(BandaiText, NeutralStyleLeavesTheStyleOut) {
  EXPECT_EQ(bandai_texts("dataset-1_walk-back", "dataset-1_normal"),
            (Texts{"walk backward", "a person walks backward", "walk backward normally", "walk back, normal"}));
}

TEST(BandaiText, LabelsGetVerbPhrasesNotIds) {
  EXPECT_EQ(bandai_texts("dataset-1_byebye", "dataset-1_chimpira")[1], "a thug waves goodbye with both hands");
  EXPECT_EQ(bandai_texts("dataset-1_dance-long", "dataset-1_normal")[0], "dance");
  EXPECT_EQ(bandai_texts("dataset-2_raise-up-right-hand", "dataset-2_exhausted")[0], "raise the right hand, exhausted");
  EXPECT_EQ(bandai_texts("dataset-1_dash", "dataset-1_not-confident")[2], "dash forward without confidence");
}

TEST(BandaiText, UnknownLabelsStillReadAsText) {
  EXPECT_EQ(bandai_texts("dataset-3_jump-high", "dataset-3_sleepy"),
            (Texts{"jump high, sleepy", "a sleepy person jumps high", "jump high in a sleepy way", "jump high"}));
  EXPECT_EQ(bandai_texts("catch", "odd")[1], "an odd person catches");
  EXPECT_EQ(strip_bandai_prefix("dataset-2_walk-turn-left"), "walk-turn-left");
  EXPECT_EQ(strip_bandai_prefix("walk"), "walk");
}

}  // namespace
}  // namespace pcmdm
