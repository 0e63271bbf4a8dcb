#pragma once
// One instruction of the text stream, P^i = (text, seconds), and the two ways users give a stream:
// "--prompt text:seconds" arguments and a prompts JSON file. Plain C++ (no LibTorch), so that the
// parsers can be fuzzed on their own (fuzz/).
#include <string>
#include <vector>

namespace pcmdm {

struct Prompt {
  std::string text;
  double seconds = 0;
};

// Bounds on what a prompt may ask for before any model sees it (the model narrows `seconds`
// further to the lengths it was trained for).
constexpr size_t kMaxPromptChars = 500;
constexpr double kMaxPromptSeconds = 3600;
constexpr size_t kMaxPromptsPerStream = 1000;

// "walk forward:3" -> {"walk forward", 3}; throws BadInput naming the argument.
Prompt parse_prompt_argument(const std::string& arg);
// [{"text": "walk forward", "seconds": 3}, ...]; throws BadInput naming the file.
std::vector<Prompt> parse_prompts_json(const std::string& json_text, const std::string& where);

}  // namespace pcmdm
