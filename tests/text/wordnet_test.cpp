// The WordNet reader on a tiny database written in the real files' layout (wndb(5)): licence lines
// before the sorted index, synsets found by byte offset, pointers and morphy's rules.
#include "text/wordnet.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

// data.verb with two synsets; returns the file and sets the second synset's offset.
std::string verb_data(int64_t& walk_offset, int64_t& stroll_offset) {
  const std::string header = "  1 This software and database is being provided\n  2 to you, the LICENSEE\n";
  walk_offset = int64_t(header.size());
  const std::string walk = std::to_string(walk_offset) + " 38 v 01 walk 0 000 | use one's feet to advance  \n";
  stroll_offset = walk_offset + int64_t(walk.size());
  char stroll[200];
  std::snprintf(
      stroll, sizeof stroll,
      "%08lld 38 v 02 stroll 0 Saunter 0 002 @ %08lld v 0000 + 00000042 n 0101 01 + 22 00 | walk leisurely  \n",
      (long long)stroll_offset, (long long)walk_offset);
  return header + walk + stroll;
}

struct TinyWordNet {
  std::string dir;
  int64_t walk = 0, stroll = 0;
};

TinyWordNet tiny_wordnet() {
  TinyWordNet t;
  t.dir = testing::make_temp_dir("wordnet");
  const std::string data = verb_data(t.walk, t.stroll);
  write_file_atomic(t.dir + "/data.verb", data);
  char index[400];
  std::snprintf(index, sizeof index,
                "  1 This software and database is being provided\n"
                "saunter v 1 1 @ 1 0 %08lld  \nstroll v 1 2 @ + 1 1 %08lld  \nwalk v 1 0 1 5 %08lld  \n",
                (long long)t.stroll, (long long)t.stroll, (long long)t.walk);
  write_file_atomic(t.dir + "/index.verb", index);
  write_file_atomic(t.dir + "/verb.exc", "strode stride\nwalken walk\n");
  for (const char* pos : {"noun", "adj", "adv"}) {
    write_file_atomic(t.dir + "/index." + pos, "  1 licence\n");
    write_file_atomic(t.dir + "/data." + pos, "  1 licence\n");
  }
  return t;
}

TEST(WordNet, FindsSensesPastTheLicenceLinesAndReadsSynsetsByOffset) {
  const TinyWordNet t = tiny_wordnet();
  const WordNet wn = WordNet::open(t.dir);
  EXPECT_EQ(wn.senses("stroll", WordPos::Verb), std::vector<int64_t>{t.stroll});
  EXPECT_EQ(wn.senses("walk", WordPos::Verb), std::vector<int64_t>{t.walk});
  EXPECT_TRUE(wn.senses("amble", WordPos::Verb).empty());
  EXPECT_TRUE(wn.senses("walk", WordPos::Noun).empty());
  EXPECT_EQ(wn.tagged_senses("walk", WordPos::Verb), 5);

  const Synset s = wn.synset(WordPos::Verb, t.stroll);
  EXPECT_EQ(s.lex_file, 38);
  EXPECT_EQ(s.words, (std::vector<std::string>{"stroll", "saunter"}));  // lower-cased
  ASSERT_EQ(s.pointers.size(), 2u);
  EXPECT_EQ(s.pointers[0].symbol, "@");
  EXPECT_EQ(s.pointers[0].offset, t.walk);
  EXPECT_EQ(s.pointers[0].source_word, 0);
  EXPECT_EQ(s.pointers[1].pos, WordPos::Noun);
  EXPECT_EQ(s.pointers[1].source_word, 1);
  EXPECT_EQ(s.pointers[1].target_word, 1);
  EXPECT_EQ(s.gloss, "walk leisurely");
  std::filesystem::remove_all(t.dir);
}

TEST(WordNet, BaseFormsFollowExceptionsThenMorphyRules) {
  const TinyWordNet t = tiny_wordnet();
  const WordNet wn = WordNet::open(t.dir);
  EXPECT_EQ(wn.base_forms("strolls", WordPos::Verb), std::vector<std::string>{"stroll"});
  EXPECT_EQ(wn.base_forms("strolling", WordPos::Verb), std::vector<std::string>{"stroll"});
  EXPECT_EQ(wn.base_forms("walked", WordPos::Verb), std::vector<std::string>{"walk"});
  EXPECT_EQ(wn.base_forms("walken", WordPos::Verb), std::vector<std::string>{"walk"});  // verb.exc
  EXPECT_EQ(wn.base_forms("walk", WordPos::Verb), std::vector<std::string>{"walk"});
  EXPECT_TRUE(wn.base_forms("strode", WordPos::Verb).empty());  // "stride" is not in this database
  std::filesystem::remove_all(t.dir);
}

// Found by fuzz/fuzz_wordnet.cpp: a lookup of a word that sorts before every line looped forever
// when the search's midpoint fell on a line's '\n' (the line after it was taken, and the range
// stopped shrinking). Every lookup must end, whatever the files hold.
TEST(WordNet, LookupsEndOnAnySortedOrUnsortedFile) {
  const TinyWordNet t = tiny_wordnet();
  for (const char* index : {"b v 1 0 1 0 00000000\nc v 1 0 1 0 00000000\n", "\n\n\n\nz\n", "c\nb\na\n\n", "\n"}) {
    write_file_atomic(t.dir + "/index.verb", index);
    write_file_atomic(t.dir + "/verb.exc", index);
    const WordNet wn = WordNet::open(t.dir);
    for (const char* word : {"a", "b", "c", "d", "", "zz"}) {
      try {  // an answer, or BadInput for a malformed line it lands on
        wn.has(word, WordPos::Verb);
        wn.base_forms(word, WordPos::Verb);
      } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::BadInput) << e.what();
      }
    }
  }
  write_file_atomic(t.dir + "/index.verb", "b v 1 0 1 0 00000000  \nc v 1 0 1 0 00000000  \n");
  EXPECT_FALSE(WordNet::open(t.dir).has("a", WordPos::Verb));
}

// Found by fuzz/fuzz_wordnet.cpp: counts near 2^64 wrapped the length checks (count * 2 + 5 became
// small) and the reader indexed past its fields. They are BadInput now.
TEST(WordNet, HugeCountsAreBadInputNotReadsPastTheLine) {
  const TinyWordNet t = tiny_wordnet();
  write_file_atomic(t.dir + "/index.verb", "walk v 1 18446744073709551611 1 0 00000000  \n");
  EXPECT_THROW(WordNet::open(t.dir).tagged_senses("walk", WordPos::Verb), Error);
  write_file_atomic(t.dir + "/index.verb", "walk v 1 0 1 0 00000000  \n");
  write_file_atomic(t.dir + "/data.verb", "00000000 38 v 8000000000000000 walk 0 000 | x\n");
  EXPECT_THROW(WordNet::open(t.dir).synset(WordPos::Verb, 0), Error);
  write_file_atomic(t.dir + "/data.verb", "00000000 38 v 01 walk 0 4611686018427387904 | x\n");
  EXPECT_THROW(WordNet::open(t.dir).synset(WordPos::Verb, 0), Error);
  EXPECT_THROW(WordNet::open(t.dir).synset(WordPos::Verb, -5), Error);
}

TEST(WordNet, BadFilesAreOneLineErrorsNamingThem) {
  const TinyWordNet t = tiny_wordnet();
  const WordNet wn = WordNet::open(t.dir);
  try {
    wn.synset(WordPos::Verb, t.stroll + 3);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("data.verb: synset"), std::string::npos) << e.what();
  }
  std::filesystem::remove(t.dir + "/index.adv");
  try {
    WordNet::open(t.dir);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("wordnet-base"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(t.dir);
}

}  // namespace
}  // namespace pcmdm
