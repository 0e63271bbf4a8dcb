#include "sampling/prompt_words.h"

#include "text/builtin_text_encoder.h"
#include "text/word_bridge.h"
#include "util/error.h"

namespace pcmdm {
namespace {

const WordTokenizer* closed_vocabulary(const MotionModel& model) {
  auto* builtin = dynamic_cast<const BuiltinTextEncoderImpl*>(model.text_module.get());
  return builtin ? &builtin->tokenizer() : nullptr;
}

}  // namespace

StreamReading read_prompt_words(const MotionModel& model, const std::vector<Prompt>& prompts, bool strict) {
  StreamReading out;
  const WordTokenizer* tokenizer = closed_vocabulary(model);
  std::unique_ptr<WordBridge> bridge;
  for (size_t i = 0; i < prompts.size(); ++i) {
    const std::string& text = prompts[i].text;
    const std::string where = "prompt " + std::to_string(i + 1);  // of the notices
    if (!tokenizer) {
      out.texts.push_back(text);
      continue;
    }
    // Prompts of known words go as they are, without WordNet (which is needed only for the others).
    std::string unknown;
    try {
      tokenizer->encode(text);
      out.texts.push_back(text);
      continue;
    } catch (const Error& e) {
      if (strict) throw;  // the encoder's own message: "unknown words in prompt 'stroll': stroll; ..."
      unknown = e.what();
    }
    if (!bridge) {
      try {
        bridge = std::make_unique<WordBridge>(tokenizer->words(), system_wordnet());
      } catch (const Error& e) {
        fail_input("", unknown + " (everyday words are read through WordNet, which is missing: " + e.what() + ")");
      }
    }
    const PromptReading r = bridge->read(text);  // errors name the prompt: "prompt 'jump': the model cannot do ..."
    tokenizer->encode(r.text);                   // empty or too long: the encoder's own message
    for (const auto& n : r.notices) out.notices.push_back(where + ": " + n);
    out.texts.push_back(r.text);
  }
  return out;
}

}  // namespace pcmdm
