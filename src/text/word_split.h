#pragma once
// How a prompt is cut into words, shared by the built-in tokenizer and the word bridge: lower-cased
// runs of letters, runs of digits as words of their own; bytes >= 0x80 count as letters, so UTF-8
// words stay whole (only ASCII is lower-cased). Plain C++.
#include <string>
#include <vector>

namespace pcmdm {

// "Walk forward, 3 steps!" -> {"walk", "forward", "3", "steps"}
std::vector<std::string> split_prompt_words(const std::string& text);

}  // namespace pcmdm
