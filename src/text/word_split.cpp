#include "text/word_split.h"

namespace pcmdm {
namespace {

enum class CharClass { Letter, Digit, Other };

CharClass classify(unsigned char c) {
  if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c >= 0x80) return CharClass::Letter;
  if (c >= '0' && c <= '9') return CharClass::Digit;
  return CharClass::Other;
}

}  // namespace

std::vector<std::string> split_prompt_words(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  CharClass current = CharClass::Other;
  for (unsigned char c : text) {
    const CharClass k = classify(c);
    if (k != current && !word.empty()) words.push_back(std::move(word)), word.clear();
    current = k;
    if (k == CharClass::Other) continue;
    word += (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : char(c);
  }
  if (!word.empty()) words.push_back(std::move(word));
  return words;
}

}  // namespace pcmdm
