#include "text/word_tokenizer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.h"
#include "util/error.h"

namespace pcmdm {
namespace {

using Words = std::vector<std::string>;
using Ids = std::vector<int64_t>;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    return e.what();
  }
  ADD_FAILURE() << "no error thrown";
  return "";
}

WordTokenizer small_tokenizer() { return WordTokenizer::build({"walk forward", "Wave left hand", "walk"}, 4); }

TEST(WordTokenizer, SplitsOnNonLettersLowerCasesAndKeepsDigitRunsAsWords) {
  EXPECT_EQ(WordTokenizer::split_words("Walk forward, 3 steps!"), (Words{"walk", "forward", "3", "steps"}));
  EXPECT_EQ(WordTokenizer::split_words("turn90degrees"), (Words{"turn", "90", "degrees"}));
  EXPECT_EQ(WordTokenizer::split_words("a person's\tarm-swing"), (Words{"a", "person", "s", "arm", "swing"}));
  EXPECT_EQ(WordTokenizer::split_words("caf\xc3\xa9 time"), (Words{"caf\xc3\xa9", "time"}));  // UTF-8 stays whole
  EXPECT_TRUE(WordTokenizer::split_words(" ,.! ").empty());
}

TEST(WordTokenizer, VocabularyIsSortedAfterPadAndReservedIds) {
  const WordTokenizer tok = small_tokenizer();
  EXPECT_EQ(tok.words(), (Words{"forward", "hand", "left", "walk", "wave"}));
  EXPECT_EQ(tok.vocab_size(), 7);  // pad, reserved unknown, 5 words
  EXPECT_EQ(tok.encode("Wave  LEFT hand"), (Ids{6, 4, 3}));
  EXPECT_EQ(tok.encode("walk forward"), (Ids{5, 2}));
}

TEST(WordTokenizer, UnknownWordsAreNamedWithTheKnownOnes) {
  const WordTokenizer tok = small_tokenizer();
  EXPECT_EQ(error_of([&] { tok.encode("moonwalk now, walk now"); }),
            "unknown words in prompt 'moonwalk now, walk now': moonwalk, now; "
            "known words (5): forward, hand, left, walk, wave");
}

TEST(WordTokenizer, KnownWordListIsTrimmedInErrors) {
  Words texts;
  for (int i = 0; i < 40; ++i)
    texts.push_back("w" + std::string(1, char('a' + i % 26)) + std::string(1, char('a' + i / 26)));
  const WordTokenizer tok = WordTokenizer::build(texts);
  const std::string msg = error_of([&] { tok.encode("jump"); });
  EXPECT_NE(msg.find("known words (40): "), std::string::npos) << msg;
  EXPECT_NE(msg.find(", ... (and 10 more)"), std::string::npos) << msg;
}

TEST(WordTokenizer, EmptyAndTooLongPromptsAreRefused) {
  const WordTokenizer tok = small_tokenizer();
  EXPECT_NE(error_of([&] { tok.encode(""); }).find("empty prompt ''"), std::string::npos);
  EXPECT_NE(error_of([&] { tok.encode(" !? "); }).find("empty prompt ' !? '"), std::string::npos);
  EXPECT_EQ(error_of([&] { tok.encode("walk walk walk walk walk"); }),
            "prompt 'walk walk walk walk walk' has 5 words; this text encoder takes at most 4");
}

TEST(WordTokenizer, MaxWordsGrowsToTheLongestDatasetText) {
  EXPECT_EQ(WordTokenizer::build({"a b c d e f"}, 4).max_words(), 6);
  EXPECT_EQ(WordTokenizer::build({"a b"}, 4).max_words(), 4);
}

TEST(WordTokenizer, BatchIsPaddedWithZerosAndMasked) {
  const WordTokenizer::Batch b = small_tokenizer().encode_batch({"walk", "wave left hand"});
  ASSERT_EQ(b.ids.sizes(), (std::vector<int64_t>{2, 3}));
  EXPECT_TRUE(b.ids.equal(torch::tensor({{5, 0, 0}, {6, 4, 3}}, torch::kLong)));
  EXPECT_TRUE(b.mask.equal(torch::tensor({{true, false, false}, {true, true, true}})));
}

TEST(WordTokenizer, SavesAndLoadsAsJson) {
  const std::string dir = testing::make_temp_dir("word-tokenizer");
  const WordTokenizer tok = small_tokenizer();
  tok.save(dir + "/vocab.json");
  const WordTokenizer back = WordTokenizer::load(dir + "/vocab.json");
  EXPECT_EQ(back.words(), tok.words());
  EXPECT_EQ(back.max_words(), 4);
  EXPECT_EQ(back.encode("wave left hand"), tok.encode("wave left hand"));
  std::filesystem::remove_all(dir);
}

TEST(WordTokenizer, RefusesMalformedVocabularies) {
  using nlohmann::json;
  EXPECT_NE(error_of([] {
              WordTokenizer::from_json(json{{"max_words", 4}}, "v.json");
            }).find("v.json: "),
            std::string::npos);
  EXPECT_EQ(error_of([] {
              WordTokenizer::from_json(json{{"max_words", 4}, {"words", {"walk", "walk"}}}, "v.json");
            }),
            "v.json: vocabulary: word 'walk' appears twice");
  EXPECT_EQ(error_of([] {
              WordTokenizer::from_json(json{{"max_words", 4}, {"words", {"Walk"}}}, "v.json");
            }),
            "v.json: vocabulary: entry 'Walk' is not one lower-case word");
  EXPECT_EQ(error_of([] {
              WordTokenizer::from_json(json{{"max_words", 0}, {"words", {"walk"}}}, "v.json");
            }),
            "v.json: vocabulary: max_words must be at least 1, got 0");
}

}  // namespace
}  // namespace pcmdm
