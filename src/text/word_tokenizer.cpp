#include "text/word_tokenizer.h"

#include <algorithm>
#include <set>

#include "text/word_split.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_file.h"

namespace pcmdm {
namespace {

std::string join(const std::vector<std::string>& items, size_t first, size_t count) {
  std::string out;
  for (size_t i = first; i < std::min(items.size(), first + count); ++i) out += (out.empty() ? "" : ", ") + items[i];
  return out;
}

// "known words (57): a, an, arm, ... (and 27 more)"
std::string known_words_text(const std::vector<std::string>& words) {
  constexpr size_t kShown = 30;
  std::string out = "known words (" + std::to_string(words.size()) + "): " + join(words, 0, kShown);
  if (words.size() > kShown) out += ", ... (and " + std::to_string(words.size() - kShown) + " more)";
  return out;
}

}  // namespace

std::vector<std::string> WordTokenizer::split_words(const std::string& text) { return split_prompt_words(text); }

WordTokenizer WordTokenizer::build(const std::vector<std::string>& texts, int max_words) {
  std::set<std::string> vocabulary;
  for (const auto& t : texts) {
    for (const auto& w : split_words(t)) vocabulary.insert(w);
    max_words = std::max(max_words, int(split_words(t).size()));
  }
  return WordTokenizer(std::vector<std::string>(vocabulary.begin(), vocabulary.end()), max_words);
}

WordTokenizer::WordTokenizer(std::vector<std::string> words, int max_words)
    : words_(std::move(words)), max_words_(max_words) {
  check_input(max_words_ >= 1, "vocabulary", "max_words must be at least 1, got " + std::to_string(max_words_));
  for (size_t i = 0; i < words_.size(); ++i) {
    const std::string& w = words_[i];
    check_input(split_words(w) == std::vector<std::string>{w}, "vocabulary",
                "entry '" + w + "' is not one lower-case word");
    check_input(ids_.emplace(w, kFirstWord + int64_t(i)).second, "vocabulary", "word '" + w + "' appears twice");
  }
}

std::vector<int64_t> WordTokenizer::encode(const std::string& prompt) const {
  const auto words = split_words(prompt);
  check_input(!words.empty(), "", "empty prompt '" + prompt + "': a prompt needs at least one word");
  std::vector<int64_t> ids;
  std::vector<std::string> unknown;
  for (const auto& w : words) {
    auto it = ids_.find(w);
    if (it == ids_.end()) {
      if (std::find(unknown.begin(), unknown.end(), w) == unknown.end()) unknown.push_back(w);
    } else {
      ids.push_back(it->second);
    }
  }
  if (!unknown.empty())
    fail_input("", "unknown words in prompt '" + prompt + "': " + join(unknown, 0, unknown.size()) + "; " +
                       known_words_text(words_));
  check_input(int(words.size()) <= max_words_, "",
              "prompt '" + prompt + "' has " + std::to_string(words.size()) +
                  " words; this text encoder takes at most " + std::to_string(max_words_));
  return ids;
}

WordTokenizer::Batch WordTokenizer::encode_batch(const std::vector<std::string>& prompts) const {
  check_input(!prompts.empty(), "", "no prompts to encode");
  std::vector<std::vector<int64_t>> rows;
  size_t longest = 0;
  for (const auto& p : prompts) {
    rows.push_back(encode(p));
    longest = std::max(longest, rows.back().size());
  }
  Batch batch;
  batch.ids = torch::full({int64_t(rows.size()), int64_t(longest)}, kPad, torch::kLong);
  batch.mask = torch::zeros({int64_t(rows.size()), int64_t(longest)}, torch::kBool);
  auto ids = batch.ids.accessor<int64_t, 2>();
  auto mask = batch.mask.accessor<bool, 2>();
  for (size_t b = 0; b < rows.size(); ++b)
    for (size_t i = 0; i < rows[b].size(); ++i) ids[b][i] = rows[b][i], mask[b][i] = true;
  return batch;
}

nlohmann::json WordTokenizer::to_json() const { return {{"max_words", max_words_}, {"words", words_}}; }

WordTokenizer WordTokenizer::from_json(const nlohmann::json& j, const std::string& where) {
  check_input(j.is_object() && j.contains("words") && j["words"].is_array(), where,
              "a word vocabulary needs \"words\": [...]");
  check_input(j.contains("max_words") && j["max_words"].is_number_integer(), where,
              "a word vocabulary needs an integer \"max_words\"");
  std::vector<std::string> words;
  for (const auto& w : j["words"]) {
    check_input(w.is_string(), where, "\"words\" must hold strings only");
    words.push_back(w.get<std::string>());
  }
  try {
    return WordTokenizer(std::move(words), j["max_words"].get<int>());
  } catch (const Error& e) {
    fail_input(where, e.what());
  }
}

void WordTokenizer::save(const std::string& path) const { write_file_atomic(path, to_json().dump(1) + "\n"); }

WordTokenizer WordTokenizer::load(const std::string& path) {
  nlohmann::json j = read_json_file(path);
  return from_json(j, path);
}

}  // namespace pcmdm
