#pragma once
// The word bridge (text/word_bridge.h) applied to a stream: with a closed-vocabulary text encoder
// (the built-in one) every prompt is read into words the model knows, and each change becomes a
// notice ("prompt 1: 'stroll' read as 'walk' (a kind of walk)"). Other encoders (CLIP) read any
// text and get the prompts as they are; `strict` turns the reading off (unknown words are refused,
// as the encoder does).
#include <string>
#include <vector>

#include "model/motion_model.h"
#include "sampling/prompt.h"

namespace pcmdm {

struct StreamReading {
  std::vector<std::string> texts;    // what the text encoder gets, one per prompt
  std::vector<std::string> notices;  // "prompt 2: 'then' dropped (...)"
};

// Prompts of known words pass as they are (WordNet is not even opened). Throws BadInput (naming
// the prompt) for a prompt the model cannot do, before any tensor work.
StreamReading read_prompt_words(const MotionModel& model, const std::vector<Prompt>& prompts, bool strict);

}  // namespace pcmdm
