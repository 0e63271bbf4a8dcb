#pragma once
// Texts for a Bandai Namco clip from its content and style labels ("dataset-2_wave-left-hand",
// "dataset-2_elderly"): several natural phrasings, so the text side learns words, not label ids:
//   "wave the left hand, elderly", "an elderly person waves the left hand",
//   "wave the left hand like an elderly person", "wave the left hand".
#include <string>
#include <vector>

namespace pcmdm {

// texts[0] is the canonical phrasing (action, style). Unknown labels still give readable text.
std::vector<std::string> bandai_texts(const std::string& content_label, const std::string& style_label);

// The action of a canonical text: the text up to its first comma ("walk forward, elderly" -> "walk
// forward"; the canonical phrasing puts the style after a comma).
std::string action_of(const std::string& text);

// "dataset-2_wave-left-hand" -> "wave-left-hand"
std::string strip_bandai_prefix(const std::string& label);

}  // namespace pcmdm
