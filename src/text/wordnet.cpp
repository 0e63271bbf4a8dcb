#include "text/wordnet.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>

#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

int pos_index(WordPos pos) { return int(pos); }

WordPos pos_from_letter(char c, const std::string& where) {
  switch (c) {
    case 'n':
      return WordPos::Noun;
    case 'v':
      return WordPos::Verb;
    case 'a':
    case 's':
      return WordPos::Adjective;  // 's': adjective satellite, stored in data.adj
    case 'r':
      return WordPos::Adverb;
  }
  fail_input(where, std::string("unknown part of speech '") + c + "'");
}

// The line of a sorted file whose first space-separated field is `key`, or an empty view.
// WordNet's files start with licence lines beginning with two spaces; they sort before any word.
std::string_view find_line(const std::string& file, const std::string& key) {
  size_t lo = 0, hi = file.size();
  while (lo < hi) {
    const size_t mid = lo + (hi - lo) / 2;
    // The line holding byte `mid` (a '\n' at mid ends that line), so that lo <= start <= mid < hi:
    // both branches below shrink [lo, hi), whatever the bytes are.
    size_t start = mid == 0 ? std::string::npos : file.rfind('\n', mid - 1);
    start = start == std::string::npos ? 0 : start + 1;
    size_t end = file.find('\n', start);
    if (end == std::string::npos) end = file.size();
    const std::string_view line(file.data() + start, end - start);
    const std::string_view word = line.substr(0, line.find(' '));
    const int c = word.compare(key);
    if (c == 0 && !line.empty() && line[0] != ' ') return line;
    if (c < 0 || (!line.empty() && line[0] == ' '))
      lo = end + 1;
    else
      hi = start;
  }
  return {};
}

std::vector<std::string> fields(std::string_view line) {
  std::vector<std::string> out;
  std::istringstream in{std::string(line)};
  for (std::string f; in >> f;) out.push_back(f);
  return out;
}

std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return s;
}

// morphy(7)'s detachment rules: {suffix, ending}.
struct Rule {
  const char* suffix;
  const char* ending;
};
const Rule kNounRules[] = {{"s", ""},      {"ses", "s"},   {"xes", "x"},   {"zes", "z"},
                           {"ches", "ch"}, {"shes", "sh"}, {"men", "man"}, {"ies", "y"}};
const Rule kVerbRules[] = {{"s", ""},   {"ies", "y"}, {"es", "e"},  {"es", ""},
                           {"ed", "e"}, {"ed", ""},   {"ing", "e"}, {"ing", ""}};
const Rule kAdjRules[] = {{"er", ""}, {"est", ""}, {"er", "e"}, {"est", "e"}};

}  // namespace

const char* word_pos_name(WordPos pos) {
  static const char* names[] = {"noun", "verb", "adj", "adv"};
  return names[pos_index(pos)];
}

std::string WordNet::default_dir() {
  const char* env = std::getenv("PCMDM_WORDNET");
  return env && *env ? env : "/usr/share/wordnet";
}

WordNet WordNet::open(const std::string& dir) {
  WordNet wn;
  wn.dir_ = dir;
  for (WordPos pos : kAllWordPos) {
    const std::string index = dir + "/index." + word_pos_name(pos);
    check_input(file_exists(index) && file_exists(dir + "/data." + word_pos_name(pos)), dir,
                "no WordNet database here (index." + std::string(word_pos_name(pos)) + " or data." +
                    word_pos_name(pos) + " missing; Debian: apt-get install wordnet-base)");
    wn.index_[pos_index(pos)] = read_file(index);
    const std::string exc = dir + "/" + word_pos_name(pos) + ".exc";
    if (file_exists(exc)) wn.exceptions_[pos_index(pos)] = read_file(exc);
  }
  return wn;
}

// lemma pos synset_cnt p_cnt [ptr_symbol...] sense_cnt tagsense_cnt synset_offset...
std::vector<std::string> WordNet::index_fields(const std::string& lemma, WordPos pos) const {
  if (lemma.empty() || lemma.find(' ') != std::string::npos) return {};
  const auto line = find_line(index_[pos_index(pos)], lemma);
  if (line.empty()) return {};
  auto f = fields(line);
  const std::string where = dir_ + "/index." + word_pos_name(pos) + ": '" + lemma + "'";
  check_input(f.size() >= 4, where, "truncated index line");
  const size_t synset_cnt = std::strtoul(f[2].c_str(), nullptr, 10);
  const size_t p_cnt = std::strtoul(f[3].c_str(), nullptr, 10);
  check_input(p_cnt < f.size() && synset_cnt < f.size() && f.size() == 4 + p_cnt + 2 + synset_cnt, where,
              "index line does not list its synsets");  // the bounds first: the sum must not wrap
  return f;
}

std::vector<int64_t> WordNet::senses(const std::string& lemma, WordPos pos) const {
  const auto f = index_fields(lemma, pos);
  std::vector<int64_t> out;
  if (f.empty()) return out;
  const size_t first = 4 + std::strtoul(f[3].c_str(), nullptr, 10) + 2;
  for (size_t i = first; i < f.size(); ++i) out.push_back(std::strtoll(f[i].c_str(), nullptr, 10));
  return out;
}

int WordNet::tagged_senses(const std::string& lemma, WordPos pos) const {
  const auto f = index_fields(lemma, pos);
  if (f.empty()) return 0;
  return std::atoi(f[4 + std::strtoul(f[3].c_str(), nullptr, 10) + 1].c_str());
}

std::vector<std::string> WordNet::base_forms(const std::string& word, WordPos pos) const {
  std::vector<std::string> out;
  auto add = [&](const std::string& w) {
    if (has(w, pos) && std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
  };
  add(word);
  const auto exc = find_line(exceptions_[pos_index(pos)], word);
  if (!exc.empty()) {
    const auto f = fields(exc);
    for (size_t i = 1; i < f.size(); ++i) add(f[i]);
  }
  const Rule* rules = nullptr;
  size_t n = 0;
  switch (pos) {
    case WordPos::Noun:
      rules = kNounRules, n = std::size(kNounRules);
      break;
    case WordPos::Verb:
      rules = kVerbRules, n = std::size(kVerbRules);
      break;
    case WordPos::Adjective:
      rules = kAdjRules, n = std::size(kAdjRules);
      break;
    case WordPos::Adverb:
      break;
  }
  for (size_t i = 0; i < n; ++i) {
    const std::string suffix = rules[i].suffix;
    if (word.size() > suffix.size() && word.compare(word.size() - suffix.size(), suffix.size(), suffix) == 0)
      add(word.substr(0, word.size() - suffix.size()) + rules[i].ending);
  }
  return out;
}

Synset WordNet::synset(WordPos pos, int64_t offset) const {
  const std::string path = dir_ + "/data." + word_pos_name(pos);
  const std::string where = path + ": synset " + std::to_string(offset);
  std::ifstream in(path, std::ios::binary);
  check_input(bool(in), path, "cannot open");
  check_input(offset >= 0, where, "negative offset");
  in.seekg(offset);
  std::string line;
  check_input(bool(std::getline(in, line)), where, "offset past the end of the file");
  const size_t bar = line.find(" | ");
  const auto f = fields(std::string_view(line).substr(0, bar));
  // synset_offset lex_filenum ss_type w_cnt word lex_id ... p_cnt [ptr] ... [frames] | gloss
  check_input(f.size() >= 4 && std::strtoll(f[0].c_str(), nullptr, 10) == offset, where,
              "no synset starts at this offset");
  Synset s;
  s.pos = pos;
  s.offset = offset;
  s.lex_file = std::atoi(f[1].c_str());
  const size_t w_cnt = std::strtoul(f[3].c_str(), nullptr, 16);
  size_t i = 4;
  // Counts are compared by division: a huge count must not wrap the product (fuzz_wordnet found it).
  check_input(f.size() > i && w_cnt <= (f.size() - i - 1) / 2, where, "truncated word list");
  for (size_t k = 0; k < w_cnt; ++k, i += 2) {
    std::string w = lower(f[i]);
    const size_t marker = w.find('(');  // adjective markers: "(a)", "(p)", "(ip)"
    if (marker != std::string::npos) w.resize(marker);
    s.words.push_back(w);
  }
  const size_t p_cnt = std::strtoul(f[i++].c_str(), nullptr, 10);
  check_input(p_cnt <= (f.size() - i) / 4, where, "truncated pointer list");
  for (size_t k = 0; k < p_cnt; ++k, i += 4) {
    SynsetPointer p;
    p.symbol = f[i];
    p.offset = std::strtoll(f[i + 1].c_str(), nullptr, 10);
    check_input(f[i + 2].size() == 1, where, "bad pointer part of speech '" + f[i + 2] + "'");
    p.pos = pos_from_letter(f[i + 2][0], where);
    const unsigned st = unsigned(std::strtoul(f[i + 3].c_str(), nullptr, 16));
    p.source_word = int(st >> 8), p.target_word = int(st & 0xff);
    s.pointers.push_back(p);
  }
  if (bar != std::string::npos) s.gloss = line.substr(bar + 3);
  while (!s.gloss.empty() && (s.gloss.back() == ' ' || s.gloss.back() == '\r')) s.gloss.pop_back();
  return s;
}

}  // namespace pcmdm
