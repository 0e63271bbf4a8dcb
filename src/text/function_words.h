#pragma once
// Closed-class English words (articles, pronouns, prepositions, conjunctions, auxiliaries,
// sequence words) and the few words that name a direction or a side. The word bridge drops an
// unknown function word instead of looking it up ("then", "down" in "sits down"), and never reads
// another word as one. Plain C++.
#include <string>

namespace pcmdm {

bool is_function_word(const std::string& word);   // lower case: "then", "the", "down", "is", "3"
bool is_direction_word(const std::string& word);  // "left", "right", "forward", "back", "up", ...

}  // namespace pcmdm
