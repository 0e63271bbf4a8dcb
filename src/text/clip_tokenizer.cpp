#include "text/clip_tokenizer.h"

#include <wctype.h>
#include <zlib.h>
#ifndef _WIN32
#include <locale.h>
#endif

#include <algorithm>
#include <climits>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "util/atomic_file.h"
#include "util/error.h"
#include "util/json_file.h"

namespace pcmdm {
namespace {

// CLIP keeps merges[1 : 49152 - 256 - 2 + 1] of its file: line 0 is a header.
constexpr size_t kNumMerges = 49152 - 256 - 2;
const std::string kStartToken = "<|startoftext|>";
const std::string kEndToken = "<|endoftext|>";
const std::string kWordEnd = "</w>";

// ---- UTF-8 -------------------------------------------------------------------------------

std::vector<char32_t> decode_utf8(const std::string& s) {
  std::vector<char32_t> out;
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = s[i];
    int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    char32_t cp = len == 1 ? c : len == 2 ? (c & 0x1f) : len == 3 ? (c & 0x0f) : (c & 0x07);
    bool ok = len > 0 && i + len <= s.size();
    for (int k = 1; ok && k < len; ++k) {
      const unsigned char d = s[i + k];
      ok = (d >> 6) == 0x2;
      cp = (cp << 6) | (d & 0x3f);
    }
    if (!ok) {  // an invalid byte becomes U+FFFD, as Python's errors="replace"
      out.push_back(0xfffd);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += len;
  }
  return out;
}

std::string encode_utf8(char32_t cp) {
  std::string out;
  if (cp < 0x80) {
    out += char(cp);
  } else if (cp < 0x800) {
    out += char(0xc0 | (cp >> 6));
    out += char(0x80 | (cp & 0x3f));
  } else if (cp < 0x10000) {
    out += char(0xe0 | (cp >> 12));
    out += char(0x80 | ((cp >> 6) & 0x3f));
    out += char(0x80 | (cp & 0x3f));
  } else {
    out += char(0xf0 | (cp >> 18));
    out += char(0x80 | ((cp >> 12) & 0x3f));
    out += char(0x80 | ((cp >> 6) & 0x3f));
    out += char(0x80 | (cp & 0x3f));
  }
  return out;
}

std::string encode_utf8(const std::vector<char32_t>& cps, size_t begin, size_t end) {
  std::string out;
  for (size_t i = begin; i < end; ++i) out += encode_utf8(cps[i]);
  return out;
}

// ---- Unicode classes (Python's \s, \p{L}, \p{N}); non-ASCII letters via the C.UTF-8 locale ----

#ifndef _WIN32
locale_t utf8_locale() {
  static locale_t loc = newlocale(LC_CTYPE_MASK, "C.UTF-8", locale_t(0));
  return loc;
}
bool wide_is_alpha(char32_t c) { return utf8_locale() ? iswalpha_l(wint_t(c), utf8_locale()) != 0 : true; }
char32_t wide_to_lower(char32_t c) { return utf8_locale() ? char32_t(towlower_l(wint_t(c), utf8_locale())) : c; }
#else  // the C runtime's wide classes are Unicode there
bool wide_is_alpha(char32_t c) { return c > 0xffff || iswalpha(wint_t(c)) != 0; }
char32_t wide_to_lower(char32_t c) { return c > 0xffff ? c : char32_t(towlower(wint_t(c))); }
#endif

bool is_space(char32_t c) {
  return (c >= 0x09 && c <= 0x0d) || (c >= 0x1c && c <= 0x20) || c == 0x85 || c == 0xa0 || c == 0x1680 ||
         (c >= 0x2000 && c <= 0x200a) || c == 0x2028 || c == 0x2029 || c == 0x202f || c == 0x205f || c == 0x3000;
}

// \p{N} for ASCII exactly; beyond, the common number blocks (Latin-1 superscripts and fractions,
// super/subscripts, number forms, enclosed numbers, full-width digits, Arabic and Devanagari digits).
bool is_number(char32_t c) {
  if (c < 0x80) return c >= '0' && c <= '9';
  return c == 0xb2 || c == 0xb3 || c == 0xb9 || (c >= 0xbc && c <= 0xbe) || (c >= 0x660 && c <= 0x669) ||
         (c >= 0x6f0 && c <= 0x6f9) || (c >= 0x966 && c <= 0x96f) || c == 0x2070 || (c >= 0x2074 && c <= 0x2079) ||
         (c >= 0x2080 && c <= 0x2089) || (c >= 0x2150 && c <= 0x2182) || (c >= 0x2460 && c <= 0x249b) ||
         (c >= 0x2776 && c <= 0x2793) || (c >= 0xff10 && c <= 0xff19);
}

bool is_letter(char32_t c) {
  if (c < 0x80) return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
  if (is_number(c) || is_space(c)) return false;
  return wide_is_alpha(c);
}

char32_t to_lower(char32_t c) {
  if (c < 0x80) return (c >= 'A' && c <= 'Z') ? c - 'A' + 'a' : c;
  return wide_to_lower(c);
}

// ---- cleaning ----------------------------------------------------------------------------

// html.unescape for numeric references and the entities prompts plausibly contain.
std::string html_unescape(const std::string& s) {
  static const std::vector<std::pair<std::string, std::string>> named = {
      {"amp", "&"}, {"lt", "<"}, {"gt", ">"}, {"quot", "\""}, {"apos", "'"}, {"nbsp", "\xc2\xa0"}};
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '&') {
      const size_t semi = s.find(';', i + 1);
      if (semi != std::string::npos && semi - i <= 10) {
        const std::string name = s.substr(i + 1, semi - i - 1);
        std::string replacement;
        if (name.size() >= 2 && name[0] == '#') {
          const bool hex = name[1] == 'x' || name[1] == 'X';
          const std::string digits = name.substr(hex ? 2 : 1);
          if (!digits.empty() &&
              digits.find_first_not_of(hex ? "0123456789abcdefABCDEF" : "0123456789") == std::string::npos) {
            const unsigned long cp = std::stoul(digits, nullptr, hex ? 16 : 10);
            if (cp > 0 && cp < 0x110000) replacement = encode_utf8(char32_t(cp));
          }
        }
        for (const auto& [n, r] : named)
          if (n == name) replacement = r;
        if (!replacement.empty()) {
          out += replacement;
          i = semi;
          continue;
        }
      }
    }
    out += s[i];
  }
  return out;
}

// ---- byte-level symbols --------------------------------------------------------------------

// CLIP's bytes_to_unicode: printable bytes map to themselves, the other 68 to 256, 257, ...
// in byte order. Returned in vocabulary order (the printable ones first).
const std::vector<std::pair<int, char32_t>>& byte_symbols() {
  static const std::vector<std::pair<int, char32_t>> table = [] {
    std::vector<std::pair<int, char32_t>> t;
    auto printable = [](int b) {
      return (b >= '!' && b <= '~') || (b >= 0xa1 && b <= 0xac) || (b >= 0xae && b <= 0xff);
    };
    for (int b = 0; b < 256; ++b)
      if (printable(b)) t.emplace_back(b, char32_t(b));
    int n = 0;
    for (int b = 0; b < 256; ++b)
      if (!printable(b)) t.emplace_back(b, char32_t(256 + n++));
    return t;
  }();
  return table;
}

const std::vector<std::string>& byte_encoder() {  // byte -> its symbol, UTF-8
  static const std::vector<std::string> enc = [] {
    std::vector<std::string> e(256);
    for (const auto& [b, cp] : byte_symbols()) e[b] = encode_utf8(cp);
    return e;
  }();
  return enc;
}

// ---- files ---------------------------------------------------------------------------------

std::string read_maybe_gzip(const std::string& path) {
  check_input(file_exists(path), path, "no such file");
  gzFile f = gzopen(path.c_str(), "rb");  // reads plain files unchanged
  if (!f) fail_input(path, "cannot open for reading");
  std::string out;
  char buf[1 << 16];
  int n;
  while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, size_t(n));
  const bool failed = n < 0;
  gzclose(f);
  check_input(!failed, path, "corrupt gzip data");
  return out;
}

// merges[1 : 1 + kNumMerges] of the file's lines, each "first second".
std::vector<std::string> merge_lines(const std::string& text, const std::string& where) {
  std::vector<std::string> merges;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header ("#version: 0.2")
  while (merges.size() < kNumMerges && std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::istringstream parts(line);
    std::string a, b, extra;
    parts >> a >> b;
    check_input(
        !a.empty() && !b.empty() && !(parts >> extra), where,
        "line " + std::to_string(merges.size() + 2) + ": expected a merge \"first second\", found '" + line + "'");
    merges.push_back(a + " " + b);
  }
  check_input(!merges.empty(), where, "no merges found");
  return merges;
}

}  // namespace

ClipTokenizer::ClipTokenizer(std::unordered_map<std::string, int64_t> encoder, const std::vector<std::string>& merges,
                             const std::string& where)
    : encoder_(std::move(encoder)), where_(where) {
  for (size_t i = 0; i < merges.size(); ++i) ranks_.emplace(merges[i], int(i));
  for (const std::string& special : {kStartToken, kEndToken})
    check_input(encoder_.count(special), where, "vocabulary lacks " + special);
  for (const auto& [token, id] : encoder_) max_id_ = std::max(max_id_, id);
}

ClipTokenizer ClipTokenizer::from_bpe_file(const std::string& path) {
  const std::vector<std::string> merges = merge_lines(read_maybe_gzip(path), path);
  // Vocabulary in CLIP's order: byte symbols, byte symbols + </w>, merges, special tokens.
  std::vector<std::string> vocab;
  for (const auto& [b, cp] : byte_symbols()) vocab.push_back(encode_utf8(cp));
  for (size_t i = 0; i < 256; ++i) vocab.push_back(vocab[i] + kWordEnd);
  for (const auto& m : merges) vocab.push_back(m.substr(0, m.find(' ')) + m.substr(m.find(' ') + 1));
  vocab.push_back(kStartToken);
  vocab.push_back(kEndToken);
  std::unordered_map<std::string, int64_t> encoder;
  for (size_t i = 0; i < vocab.size(); ++i) encoder.emplace(vocab[i], int64_t(i));
  return ClipTokenizer(std::move(encoder), merges, path);
}

ClipTokenizer ClipTokenizer::from_hugging_face(const std::string& vocab_json, const std::string& merges_txt) {
  nlohmann::json j = read_json_file(vocab_json);
  check_input(j.is_object(), vocab_json, "expected an object mapping tokens to ids");
  std::unordered_map<std::string, int64_t> encoder;
  for (const auto& [token, id] : j.items()) {
    check_input(id.is_number_integer() && id.get<int64_t>() >= 0, vocab_json,
                "token '" + token + "' has no non-negative integer id");
    encoder.emplace(token, id.get<int64_t>());
  }
  return ClipTokenizer(std::move(encoder), merge_lines(read_file(merges_txt), merges_txt), vocab_json);
}

ClipTokenizer ClipTokenizer::load(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    const fs::path dir(path);
    if (fs::exists(dir / "vocab.json", ec) && fs::exists(dir / "merges.txt", ec))
      return from_hugging_face((dir / "vocab.json").string(), (dir / "merges.txt").string());
    if (fs::exists(dir / "bpe_simple_vocab_16e6.txt.gz", ec))
      return from_bpe_file((dir / "bpe_simple_vocab_16e6.txt.gz").string());
    fail_input(path, "no CLIP tokenizer here: expected vocab.json + merges.txt, or bpe_simple_vocab_16e6.txt.gz");
  }
  return from_bpe_file(path);
}

std::string ClipTokenizer::clean(const std::string& text) {
  const std::vector<char32_t> cps = decode_utf8(html_unescape(html_unescape(text)));
  std::string out;
  bool pending_space = false;
  for (char32_t c : cps) {
    if (is_space(c)) {
      pending_space = !out.empty();
      continue;
    }
    if (pending_space) out += ' ';
    pending_space = false;
    out += encode_utf8(to_lower(c));
  }
  return out;
}

std::vector<std::string> ClipTokenizer::pre_tokenize(const std::string& cleaned) {
  const std::vector<char32_t> s = decode_utf8(cleaned);
  auto starts_with = [&](size_t i, const std::string& ascii) {
    if (i + ascii.size() > s.size()) return false;
    for (size_t k = 0; k < ascii.size(); ++k)
      if (s[i + k] != char32_t(ascii[k])) return false;
    return true;
  };
  std::vector<std::string> tokens;
  for (size_t i = 0; i < s.size();) {
    size_t end = i;
    for (const std::string& literal : {kStartToken, kEndToken, std::string("'s"), std::string("'t"), std::string("'re"),
                                       std::string("'ve"), std::string("'m"), std::string("'ll"), std::string("'d")})
      if (end == i && starts_with(i, literal)) end = i + literal.size();
    if (end == i && is_letter(s[i])) {
      while (end < s.size() && is_letter(s[end])) ++end;
    } else if (end == i && is_number(s[i])) {
      end = i + 1;
    } else if (end == i && !is_space(s[i])) {
      while (end < s.size() && !is_space(s[end]) && !is_letter(s[end]) && !is_number(s[end])) ++end;
    }
    if (end == i) {  // whitespace between tokens
      ++i;
      continue;
    }
    tokens.push_back(encode_utf8(s, i, end));
    i = end;
  }
  return tokens;
}

// Byte-pair encoding of one pre-token: start from its byte symbols (the last one marked as a
// word end) and repeatedly merge the adjacent pair of lowest rank, everywhere, until none is ranked.
std::vector<std::string> ClipTokenizer::bpe(const std::string& token) const {
  if (token == kStartToken || token == kEndToken) return {token};
  std::vector<std::string> word;
  for (unsigned char b : token) word.push_back(byte_encoder()[b]);
  word.back() += kWordEnd;
  while (word.size() > 1) {
    int best_rank = INT_MAX;
    std::string first, second;
    for (size_t i = 0; i + 1 < word.size(); ++i) {
      auto it = ranks_.find(word[i] + " " + word[i + 1]);
      if (it != ranks_.end() && it->second < best_rank) {
        best_rank = it->second;
        first = word[i];
        second = word[i + 1];
      }
    }
    if (best_rank == INT_MAX) break;
    std::vector<std::string> merged;
    for (size_t i = 0; i < word.size(); ++i) {
      if (i + 1 < word.size() && word[i] == first && word[i + 1] == second) {
        merged.push_back(first + second);
        ++i;
      } else {
        merged.push_back(word[i]);
      }
    }
    word = std::move(merged);
  }
  return word;
}

std::vector<int64_t> ClipTokenizer::encode(const std::string& text) const {
  std::vector<int64_t> ids;
  for (const std::string& token : pre_tokenize(clean(text))) {
    for (const std::string& piece : bpe(token)) {
      auto it = encoder_.find(piece);
      if (it == encoder_.end()) fail_input(where_, "vocabulary has no id for token '" + piece + "'");
      ids.push_back(it->second);
    }
  }
  return ids;
}

std::vector<int64_t> ClipTokenizer::tokenize(const std::string& text, int context_length) const {
  if (context_length < 2) fail_internal("ClipTokenizer: context length must be at least 2");
  const int64_t start = encoder_.at(kStartToken), end = encoder_.at(kEndToken);
  std::vector<int64_t> ids = {start};
  for (int64_t id : encode(text)) ids.push_back(id);
  ids.push_back(end);
  if (int(ids.size()) > context_length) {
    ids.resize(size_t(context_length));
    ids.back() = end;
  }
  ids.resize(size_t(context_length), 0);
  return ids;
}

torch::Tensor ClipTokenizer::tokenize_batch(const std::vector<std::string>& texts, int context_length) const {
  torch::Tensor out = torch::zeros({int64_t(texts.size()), context_length}, torch::kLong);
  auto acc = out.accessor<int64_t, 2>();
  for (size_t b = 0; b < texts.size(); ++b) {
    const std::vector<int64_t> ids = tokenize(texts[b], context_length);
    for (int i = 0; i < context_length; ++i) acc[b][i] = ids[size_t(i)];
  }
  return out;
}

}  // namespace pcmdm
