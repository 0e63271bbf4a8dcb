#pragma once
// The built-in encoder's tokenizer: lower-cased words (runs of letters; runs of digits are words
// too), with a closed vocabulary built from the dataset's texts. A prompt with a word outside the
// vocabulary is refused with an error naming the word: the model never silently ignores words.
#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>
#include <vector>

namespace pcmdm {

class WordTokenizer {
 public:
  static constexpr int64_t kPad = 0;
  static constexpr int64_t kUnknown = 1;  // reserved (e.g. word dropout in training); never produced
  static constexpr int64_t kFirstWord = 2;

  // "Walk forward, 3 steps!" -> {"walk", "forward", "3", "steps"}. Bytes >= 0x80 count as letters,
  // so UTF-8 words stay whole; only ASCII is lower-cased.
  static std::vector<std::string> split_words(const std::string& text);

  // Vocabulary = every word of `texts`, sorted (ids are deterministic). `max_words` bounds the
  // prompt length; it is raised to the longest text when that is longer.
  static WordTokenizer build(const std::vector<std::string>& texts, int max_words = 32);

  WordTokenizer() = default;
  WordTokenizer(std::vector<std::string> words, int max_words);

  // Word ids of one prompt. Throws BadInput for an empty prompt, a prompt of more than
  // max_words() words, or unknown words (all of them named, with known words listed).
  std::vector<int64_t> encode(const std::string& prompt) const;

  struct Batch {
    torch::Tensor ids;   // [B, L] int64, kPad after the last word; L = longest prompt of the batch
    torch::Tensor mask;  // [B, L] bool, true at words
  };
  Batch encode_batch(const std::vector<std::string>& prompts) const;  // on the CPU

  int64_t vocab_size() const { return kFirstWord + int64_t(words_.size()); }
  int max_words() const { return max_words_; }
  const std::vector<std::string>& words() const { return words_; }
  bool knows(const std::string& word) const { return ids_.count(word) != 0; }

  // {"max_words": 32, "words": ["a", "an", ...]}; ids follow the order of "words".
  nlohmann::json to_json() const;
  static WordTokenizer from_json(const nlohmann::json& j, const std::string& where);
  void save(const std::string& path) const;  // atomic
  static WordTokenizer load(const std::string& path);

 private:
  std::vector<std::string> words_;
  std::unordered_map<std::string, int64_t> ids_;
  int max_words_ = 32;
};

}  // namespace pcmdm
