#include "text/word_bridge.h"

#include <algorithm>
#include <mutex>

#include "text/function_words.h"
#include "text/word_split.h"
#include "util/error.h"

namespace pcmdm {
namespace {

// Only the first senses of a word are followed: rare senses lead far from what a person means
// ("jump" has 15 verb senses, one of them "enter eagerly").
constexpr size_t kSensesFollowed = 4;
// Relations, closest first; a candidate's cost is its relation's plus its sense's rank (0, 1, ...).
constexpr double kSynonym = 1, kRelated = 2, kHypernym = 3, kHypernym2 = 4.5;
constexpr double kMaxCost = 5.5;
constexpr int kNounBody = 8;  // lexicographer file noun.body

// Lexicographer files of verbs a body does (wndb(5), lexnames(5)): verb.body, verb.communication,
// verb.competition, verb.contact, verb.motion.
bool is_action_lex_file(int lex_file) {
  return lex_file == 29 || lex_file == 32 || lex_file == 33 || lex_file == 35 || lex_file == 38;
}

// A verb names something a body does when one of its two commonest senses does ("raise": sense 1
// is "raise the level of", sense 2 "lift").
bool names_action(const WordNet& wordnet, const std::string& verb) {
  const auto senses = wordnet.senses(verb, WordPos::Verb);
  for (size_t i = 0; i < std::min<size_t>(senses.size(), 2); ++i)
    if (is_action_lex_file(wordnet.synset(WordPos::Verb, senses[i]).lex_file)) return true;
  return false;
}

// Whether `word` is mostly used as a verb ("jump", "sits"), not as a noun or modifier ("ball",
// "slowly"), by how many of its senses occur in WordNet's tagged corpus.
bool mostly_a_verb(const WordNet& wordnet, const std::string& word) {
  int verb = -1, other = 0;
  for (WordPos pos : kAllWordPos)
    for (const auto& base : wordnet.base_forms(word, pos)) {
      const int n = wordnet.tagged_senses(base, pos);
      if (pos == WordPos::Verb)
        verb = std::max(verb, n);
      else
        other = std::max(other, n);
    }
  return verb >= other && verb >= 0;
}

std::string join(const std::vector<std::string>& items, const char* sep = ", ") {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

void add_unique(std::vector<std::string>& v, const std::string& s) {
  if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
}

}  // namespace

struct WordBridge::Reading {
  enum class Kind { Known, Mapped, Dropped, Unreadable } kind = Kind::Unreadable;
  std::string as;        // Known, Mapped: the word the encoder gets
  std::string relation;  // Mapped: "a form of it", "a synonym", "related", "a kind of <as>"
};

WordBridge::WordBridge(std::vector<std::string> vocabulary, std::shared_ptr<const WordNet> wordnet)
    : vocabulary_(std::move(vocabulary)), wordnet_(std::move(wordnet)) {
  std::sort(vocabulary_.begin(), vocabulary_.end());
  for (const auto& w : vocabulary_) {
    if (is_function_word(w) || is_direction_word(w)) {
      words_.other.push_back(w);
      continue;
    }
    // A participle the dictionary lists as an adjective ("tired", "exhausted") is a style.
    const bool adjective = wordnet_->has(w, WordPos::Adjective);
    // A body part is not an action, though "hand" is a verb too.
    bool body_part = false;
    for (const auto& base : wordnet_->base_forms(w, WordPos::Noun)) {
      const auto senses = wordnet_->senses(base, WordPos::Noun);
      body_part = body_part || wordnet_->synset(WordPos::Noun, senses[0]).lex_file == kNounBody;
    }
    bool action = false;
    for (const auto& base :
         adjective || body_part ? std::vector<std::string>{} : wordnet_->base_forms(w, WordPos::Verb)) {
      if (names_action(*wordnet_, base)) {
        add_unique(words_.actions, base);
        action = true;
        break;
      }
    }
    if (action) {
      action_forms_.push_back(w);
    } else if (adjective || !wordnet_->base_forms(w, WordPos::Adjective).empty()) {
      words_.styles.push_back(w);
    } else {
      words_.other.push_back(w);
    }
  }
  std::sort(words_.actions.begin(), words_.actions.end());
}

bool WordBridge::known(const std::string& w) const {
  return std::binary_search(vocabulary_.begin(), vocabulary_.end(), w);
}

bool WordBridge::is_action(const std::string& w) const {
  return std::find(action_forms_.begin(), action_forms_.end(), w) != action_forms_.end();
}

std::string WordBridge::known_summary() const {
  std::string s = "actions: " + (words_.actions.empty() ? std::string("(none)") : join(words_.actions));
  if (!words_.styles.empty()) s += "; styles: " + join(words_.styles);
  return s;
}

WordBridge::Reading WordBridge::read_word(const std::string& word) const {
  Reading r;
  if (known(word)) return r.kind = Reading::Kind::Known, r.as = word, r;
  // A form of a known word: "walking", "waved", "ran", "happier".
  for (WordPos pos : kAllWordPos)
    for (const auto& base : wordnet_->base_forms(word, pos))
      if (known(base)) return r.kind = Reading::Kind::Mapped, r.as = base, r.relation = "a form of it", r;
  if (is_function_word(word)) return r.kind = Reading::Kind::Dropped, r;

  double best = kMaxCost + 1;
  WordPos from = WordPos::Verb;
  auto consider = [&](double cost, const std::string& candidate, const std::string& relation) {
    // Only a verb sense is read as an action: a "ball" is not a dance, though one sense says so.
    if (from != WordPos::Verb && is_action(candidate)) return;
    if (cost < best && known(candidate) && !is_function_word(candidate))
      best = cost, r.kind = Reading::Kind::Mapped, r.as = candidate, r.relation = relation;
  };
  for (WordPos pos : kAllWordPos) {
    from = pos;
    for (const auto& form : wordnet_->base_forms(word, pos)) {
      const auto senses = wordnet_->senses(form, pos);
      for (size_t rank = 0; rank < std::min(senses.size(), kSensesFollowed); ++rank) {
        const Synset s = wordnet_->synset(pos, senses[rank]);
        const int self = int(std::find(s.words.begin(), s.words.end(), form) - s.words.begin()) + 1;
        for (const auto& w : s.words) consider(kSynonym + rank, w, "a synonym");
        for (const auto& p : s.pointers) {
          if (p.source_word != 0 && p.source_word != self) continue;  // another word's lexical link
          const bool hypernym = p.symbol == "@" || p.symbol == "@i";
          const bool related = p.symbol == "$" || p.symbol == "&" || p.symbol == "^" || p.symbol == "+" ||
                               p.symbol == "\\" || p.symbol == "<";
          if (!hypernym && !related) continue;
          const double cost = (hypernym ? kHypernym : kRelated) + rank;
          if (cost >= best) continue;
          const Synset t = wordnet_->synset(p.pos, p.offset);
          for (size_t i = 0; i < t.words.size(); ++i)
            if (p.target_word == 0 || p.target_word == int(i) + 1)
              consider(cost, t.words[i], hypernym ? "a kind of " + t.words[i] : "related");
          if (!hypernym || kHypernym2 + rank >= best) continue;
          for (const auto& q : t.pointers) {
            if (q.symbol != "@" && q.symbol != "@i") continue;
            for (const auto& w : wordnet_->synset(q.pos, q.offset).words)
              consider(kHypernym2 + rank, w, "a kind of " + w);
          }
        }
      }
    }
  }
  if (r.kind == Reading::Kind::Mapped) {
    // Keep a third-person -s: "strolls" -> "walks" when the model knows that form.
    for (const char* s : {"s", "es"}) {
      const std::string suffix = s;
      const bool inflected = word.size() > suffix.size() &&
                             word.compare(word.size() - suffix.size(), suffix.size(), suffix) == 0 &&
                             wordnet_->has(word.substr(0, word.size() - suffix.size()), WordPos::Verb);
      if (inflected && known(r.as + suffix)) {
        r.as += suffix;
        break;
      }
    }
  }
  if (r.kind == Reading::Kind::Unreadable && !mostly_a_verb(*wordnet_, word)) r.kind = Reading::Kind::Dropped;
  return r;
}

PromptReading WordBridge::read(const std::string& prompt) const {
  PromptReading out;
  out.text = prompt;
  const auto words = split_prompt_words(prompt);
  if (words.empty()) return out;  // the encoder refuses an empty prompt with its own message
  const std::string where = "prompt '" + prompt + "'";
  std::vector<std::string> read_words, unreadable;
  bool changed = false;
  for (const auto& w : words) {
    const Reading r = read_word(w);
    switch (r.kind) {
      case Reading::Kind::Known:
        read_words.push_back(w);
        break;
      case Reading::Kind::Mapped:
        read_words.push_back(r.as);
        out.notices.push_back("'" + w + "' read as '" + r.as + "' (" + r.relation + ")");
        changed = true;
        break;
      case Reading::Kind::Dropped:
        out.notices.push_back(
            "'" + w + "' dropped (" +
            (is_function_word(w) ? "a word the model has not learned" : "no word the model knows is close") + ")");
        changed = true;
        break;
      case Reading::Kind::Unreadable:
        add_unique(unreadable, "'" + w + "'");
        break;
    }
  }
  const bool action = std::any_of(read_words.begin(), read_words.end(), [&](const auto& w) { return is_action(w); });
  if (!unreadable.empty())
    fail_input(where, "the model cannot do " + join(unreadable, " or ") + " (it knows no word close to it); it knows " +
                          known_summary() + " (pcmdm info lists every word; --strict-words turns this reading off)");
  if (!action) {
    const std::string reading = changed ? " (read as '" + join(read_words, " ") + "')" : "";
    fail_input(where, "names nothing the model can do" + reading + "; it knows " + known_summary());
  }
  if (changed) out.text = join(read_words, " ");
  return out;
}

std::shared_ptr<const WordNet> system_wordnet() {
  static std::mutex mutex;
  static std::shared_ptr<const WordNet> wordnet;
  std::lock_guard<std::mutex> lock(mutex);
  if (!wordnet) wordnet = std::make_shared<const WordNet>(WordNet::open(WordNet::default_dir()));
  return wordnet;
}

}  // namespace pcmdm
