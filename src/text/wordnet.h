#pragma once
// A reader of the WordNet 3.0 database files (Debian `wordnet-base`, /usr/share/wordnet): the
// plain-text index.<pos>, data.<pos> and <pos>.exc files described in wndb(5) and morphy(7).
// Plain C++ (no LibTorch).
//
// Why our own reader and not libwordnet (`wordnet-dev`, wn.h): libwordnet keeps its open files and
// search results in global variables (not safe for the server's request threads), prints its own
// messages, and finds its data only through $WNHOME/$WNSEARCHDIR. The part we need, looking a word
// up and following a synset's pointers, is binary search over sorted lines and a seek to a byte
// offset, which is short to write, testable on small files, and easy to point at any folder.
#include <cstdint>
#include <string>
#include <vector>

namespace pcmdm {

enum class WordPos { Noun, Verb, Adjective, Adverb };
constexpr WordPos kAllWordPos[] = {WordPos::Verb, WordPos::Noun, WordPos::Adjective, WordPos::Adverb};
const char* word_pos_name(WordPos pos);  // "noun", "verb", "adj", "adv" (the files' suffixes)

struct SynsetPointer {
  std::string symbol;  // "@" hypernym, "$" verb group, "+" derivation, "&" similar to, ... (wninput(5))
  WordPos pos = WordPos::Noun;
  int64_t offset = 0;
  int source_word = 0, target_word = 0;  // 1-based words of a lexical pointer; 0 = the whole synset
};

struct Synset {
  WordPos pos = WordPos::Noun;
  int64_t offset = 0;
  int lex_file = 0;                // lexicographer file number: 29 verb.body, 38 verb.motion, ...
  std::vector<std::string> words;  // lower case, '_' between the parts of a collocation
  std::vector<SynsetPointer> pointers;
  std::string gloss;
};

class WordNet {
 public:
  // $PCMDM_WORDNET when set, else /usr/share/wordnet (Debian's wordnet-base).
  static std::string default_dir();
  // Reads the index and exception files (about 6 MB); data files are read per synset.
  // Throws BadInput naming the folder when a file is missing.
  static WordNet open(const std::string& dir);

  // Synset offsets of `lemma` as `pos`, most frequent sense first; empty when not in WordNet.
  std::vector<int64_t> senses(const std::string& lemma, WordPos pos) const;
  bool has(const std::string& lemma, WordPos pos) const { return !senses(lemma, pos).empty(); }
  // How many of those senses occur in WordNet's tagged corpus (the index's tagsense_cnt): a rough
  // measure of how common the word is as `pos` (0 when not in WordNet).
  int tagged_senses(const std::string& lemma, WordPos pos) const;
  // WordNet's morphy: the base forms of `word` as `pos` that are in WordNet ("ran" -> "run",
  // "walks" -> "walk", "happier" -> "happy"), the word itself first when it is one.
  std::vector<std::string> base_forms(const std::string& word, WordPos pos) const;
  // One synset of data.<pos>; throws BadInput when the offset does not start a synset line.
  Synset synset(WordPos pos, int64_t offset) const;

  const std::string& dir() const { return dir_; }

 private:
  std::vector<std::string> index_fields(const std::string& lemma, WordPos pos) const;

  std::string dir_;
  std::string index_[4];       // index.<pos>, whole files (sorted lines)
  std::string exceptions_[4];  // <pos>.exc, whole files (sorted lines)
};

}  // namespace pcmdm
