#pragma once
// The word bridge between a prompt in everyday words and a closed-vocabulary text encoder (the
// built-in one): every word the model does not know is read, through WordNet, as the closest word
// it does know ("stroll" -> "walk"), or dropped when it is a function word ("then"), and the prompt
// is refused when it names nothing the model can do. Every change is reported as a notice.
// Plain C++ (no LibTorch). See docs/TEXT.md, "Everyday words".
#include <memory>
#include <string>
#include <vector>

#include "text/wordnet.h"

namespace pcmdm {

// The vocabulary sorted into what a user can ask for. Actions: words whose first WordNet verb
// sense is a bodily movement, contact or communication (walk, kick, wave), as base forms; styles:
// adjectives (happy, elderly); other: every other known word (hand, person, the, ...).
struct ModelWords {
  std::vector<std::string> actions, styles, other;
};

struct PromptReading {
  std::string text;                  // what the text encoder gets; the prompt itself when unchanged
  std::vector<std::string> notices;  // "'stroll' read as 'walk'", "'then' dropped (...)"
};

class WordBridge {
 public:
  // `vocabulary`: the encoder's words (WordTokenizer::words()).
  WordBridge(std::vector<std::string> vocabulary, std::shared_ptr<const WordNet> wordnet);

  // Throws BadInput naming the prompt when a word cannot be read as a known one, or when what is
  // left names no action; the message lists the actions and styles the model knows.
  PromptReading read(const std::string& prompt) const;

  const ModelWords& model_words() const { return words_; }
  // "actions: bow, dance, ...; styles: active, angry, ..."
  std::string known_summary() const;

 private:
  struct Reading;  // one word's reading
  Reading read_word(const std::string& word) const;
  bool known(const std::string& w) const;
  bool is_action(const std::string& known_word) const;

  std::vector<std::string> vocabulary_;  // sorted
  std::shared_ptr<const WordNet> wordnet_;
  ModelWords words_;
  std::vector<std::string> action_forms_;  // every known word that names an action (walk, walks)
};

// The system's WordNet (WordNet::default_dir()), opened once per process; thread-safe. Throws
// BadInput when it is not installed.
std::shared_ptr<const WordNet> system_wordnet();

}  // namespace pcmdm
