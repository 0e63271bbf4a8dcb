#include "text/clip_tokenizer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

using Ids = std::vector<int64_t>;
using Strings = std::vector<std::string>;

// How the expected ids are derived by hand from bpe_simple_vocab_16e6.txt.gz (zcat it):
//  - ids 0..255 are the byte symbols in CLIP's bytes_to_unicode order, which starts with the
//    printable ASCII '!' (33) .. '~' (126): a character c in that range has id c - 33, and
//    256 + (c - 33) as a word end ("c</w>"). So "a</w>" = 256 + 64 = 320, "!</w>" = 256,
//    "9</w>" = 256 + 24 = 280, "0</w>" = 256 + 15 = 271.
//  - the merge on line n of the file (line 1 is the header) creates the token with id
//    512 + (n - 2); a word is one token when its final merge exists: "c at</w>" is line 1858,
//    so "cat</w>" = 2368; "wal k</w>" line 1864 -> "walk</w>" = 2374; "for ward</w>" line 1832
//    -> 2342; "ju mp</w>" line 5913 -> 6423; "i t</w>" line 75 -> "it</w>" = 585;
//    "' s</w>" line 58 -> "'s</w>" = 568; "! !</w>" line 238 -> "!!</w>" = 748.
//    (Each of these is the last of its word's merges; the earlier ones, e.g. "a t</w>" line 26
//    for "cat", have lower line numbers, i.e. higher priority, as BPE needs.)
class ClipBpeFile : public ::testing::Test {
 protected:
  void SetUp() override {
    PCMDM_REQUIRE_SHARED(path, "data/clip/bpe_simple_vocab_16e6.txt.gz");
    if (!file_exists(path)) GTEST_SKIP() << path << " not found";
    static const ClipTokenizer loaded = ClipTokenizer::from_bpe_file(path);  // once for the suite
    tokenizer_ = &loaded;
  }
  Ids bracketed(const std::string& text) const {
    Ids ids = {ClipTokenizer::kStartOfText};
    for (int64_t id : tokenizer_->encode(text)) ids.push_back(id);
    ids.push_back(ClipTokenizer::kEndOfText);
    return ids;
  }
  const ClipTokenizer* tokenizer_ = nullptr;
};

TEST_F(ClipBpeFile, APhotoOfACatGivesClipsIds) {
  EXPECT_EQ(bracketed("a photo of a cat"), (Ids{49406, 320, 1125, 539, 320, 2368, 49407}));
  EXPECT_EQ(tokenizer_->vocab_size(), 49408);
}

TEST_F(ClipBpeFile, HandDerivedWordsFromTheMergesFile) {
  EXPECT_EQ(tokenizer_->encode("walk forward"), (Ids{2374, 2342}));
  EXPECT_EQ(tokenizer_->encode("jump 90"), (Ids{6423, 280, 271}));  // digits are single tokens
  EXPECT_EQ(tokenizer_->encode("it's a cat!!"), (Ids{585, 568, 320, 2368, 748}));
}

TEST_F(ClipBpeFile, CaseAndWhitespaceDoNotMatter) {
  EXPECT_EQ(tokenizer_->encode("  A \t PHOTO\nof   a Cat "), tokenizer_->encode("a photo of a cat"));
}

TEST_F(ClipBpeFile, TokenizePadsToContextLengthAndTruncatesLikeClip) {
  const Ids short_ids = tokenizer_->tokenize("a cat");
  ASSERT_EQ(short_ids.size(), 77u);
  EXPECT_EQ(Ids(short_ids.begin(), short_ids.begin() + 5), (Ids{49406, 320, 2368, 49407, 0}));
  EXPECT_EQ(short_ids.back(), 0);

  std::string long_text;
  for (int i = 0; i < 100; ++i) long_text += "a ";
  const Ids long_ids = tokenizer_->tokenize(long_text);
  ASSERT_EQ(long_ids.size(), 77u);
  EXPECT_EQ(long_ids.front(), 49406);
  EXPECT_EQ(long_ids[75], 320);
  EXPECT_EQ(long_ids.back(), 49407);

  const torch::Tensor batch = tokenizer_->tokenize_batch({"a cat", "a photo of a cat"});
  EXPECT_EQ(batch.sizes(), (std::vector<int64_t>{2, 77}));
  EXPECT_EQ(batch[1][5].item<int64_t>(), 2368);
}

TEST(ClipTokenizer, CleaningUnescapesHtmlCollapsesWhitespaceAndLowerCases) {
  EXPECT_EQ(ClipTokenizer::clean("  A&amp;amp;B \t\n Photo&#33; "), "a&b photo!");
  EXPECT_EQ(ClipTokenizer::clean("\xC3\x89T\xC3\x89"), "\xC3\xA9t\xC3\xA9");  // ÉTÉ -> été
}

TEST(ClipTokenizer, PreTokenizationFollowsClipsPattern) {
  EXPECT_EQ(ClipTokenizer::pre_tokenize("it's a cat!! 90 you'll"),
            (Strings{"it", "'s", "a", "cat", "!!", "9", "0", "you", "'ll"}));
  EXPECT_EQ(ClipTokenizer::pre_tokenize("x<|endoftext|>y ?!'x"), (Strings{"x", "<|endoftext|>", "y", "?!'", "x"}));
  EXPECT_EQ(ClipTokenizer::pre_tokenize("caf\xc3\xa9"), (Strings{"caf\xc3\xa9"}));
}

// A hand-made Hugging Face pair: merges "c a" (rank 0) then "ca t</w>" (rank 1).
TEST(ClipTokenizer, HuggingFaceVocabAndMergesPairIsUsed) {
  const std::string dir = testing::make_temp_dir("clip-hf");
  write_file_atomic(
      dir + "/vocab.json",
      R"({"c":0,"a":1,"t":2,"t</w>":3,"a</w>":4,"ca":5,"cat</w>":6,"<|startoftext|>":7,"<|endoftext|>":8})");
  write_file_atomic(dir + "/merges.txt", "#version: 0.2\nc a\nca t</w>\n");
  const ClipTokenizer tok = ClipTokenizer::load(dir);
  EXPECT_EQ(tok.encode("cat a"), (Ids{6, 4}));
  EXPECT_EQ(tok.encode("tat"), (Ids{2, 1, 3}));  // no merge applies
  EXPECT_EQ(tok.tokenize("cat", 5), (Ids{7, 6, 8, 0, 0}));
  EXPECT_EQ(tok.encode("act"), (Ids{1, 0, 3}));  // "a c" and "c t</w>" are no merges
  try {
    tok.encode("cc");  // "c</w>" is not in this vocabulary
    ADD_FAILURE() << "missing token accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), dir + "/vocab.json: vocabulary has no id for token 'c</w>'");
  }
  std::filesystem::remove_all(dir);
}

TEST(ClipTokenizer, MissingTokenizerFilesAreReported) {
  const std::string dir = testing::make_temp_dir("clip-none");
  try {
    ClipTokenizer::load(dir);
    ADD_FAILURE() << "empty directory accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected vocab.json + merges.txt"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ClipTokenizer::load(dir + "/absent.txt.gz"), Error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pcmdm
