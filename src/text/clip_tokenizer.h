#pragma once
// The CLIP BPE tokenizer (Radford et al. 2021, "simple_tokenizer"): text cleaning, the CLIP
// pre-tokenisation pattern, byte-to-unicode mapping and byte-pair merges with "</w>" word ends.
// Ids: 256 byte symbols, 256 byte symbols + "</w>", one id per merge (in file order), then
// <|startoftext|> 49406 and <|endoftext|> 49407. A prompt becomes
// [49406, bpe ids..., 49407, 0, ...] of the context length (77).
#include <torch/torch.h>

#include <string>
#include <unordered_map>
#include <vector>

namespace pcmdm {

class ClipTokenizer {
 public:
  static constexpr int64_t kStartOfText = 49406;
  static constexpr int64_t kEndOfText = 49407;
  static constexpr int kContextLength = 77;

  // CLIP's own merges file (bpe_simple_vocab_16e6.txt.gz), gzip-compressed or plain.
  static ClipTokenizer from_bpe_file(const std::string& path);
  // A Hugging Face pair (vocab.json: token -> id, merges.txt: "a b" lines).
  static ClipTokenizer from_hugging_face(const std::string& vocab_json, const std::string& merges_txt);
  // A directory holding vocab.json + merges.txt, or bpe_simple_vocab_16e6.txt.gz; or the .gz
  // file itself. Throws BadInput saying what was looked for.
  static ClipTokenizer load(const std::string& path);

  // BPE ids of the cleaned text, without start/end tokens.
  std::vector<int64_t> encode(const std::string& text) const;
  // [start, ids..., end] zero-padded to context_length; longer texts are cut and end with
  // <|endoftext|>, as clip.tokenize(..., truncate=True) does.
  std::vector<int64_t> tokenize(const std::string& text, int context_length = kContextLength) const;
  torch::Tensor tokenize_batch(const std::vector<std::string>& texts,
                               int context_length = kContextLength) const;  // [B, L] int64

  int64_t vocab_size() const { return int64_t(encoder_.size()); }
  int64_t max_id() const { return max_id_; }

  // CLIP's text cleaning: HTML entities unescaped (twice), whitespace runs collapsed to one
  // space, trimmed, lower-cased.
  static std::string clean(const std::string& text);
  // CLIP's pattern: <|startoftext|>, <|endoftext|>, 's 't 're 've 'm 'll 'd, runs of letters,
  // single digits, runs of other non-space characters.
  static std::vector<std::string> pre_tokenize(const std::string& cleaned);

 private:
  ClipTokenizer(std::unordered_map<std::string, int64_t> encoder, const std::vector<std::string>& merges,
                const std::string& where);
  std::vector<std::string> bpe(const std::string& token) const;

  std::unordered_map<std::string, int64_t> encoder_;  // token -> id
  std::unordered_map<std::string, int> ranks_;        // "first second" -> merge priority
  std::string where_;
  int64_t max_id_ = 0;
};

}  // namespace pcmdm
