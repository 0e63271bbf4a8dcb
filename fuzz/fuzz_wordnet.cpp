// The WordNet database reader (text/wordnet.h) on arbitrary files: the input is split at '\x01'
// into a word to look up, then index.verb, verb.exc and data.verb (the other parts of speech get
// empty files), written to a folder of this process. Every lookup the word bridge makes is run:
// senses, tagged senses, base forms, and every synset the index points at.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "fuzz_input.h"
#include "text/wordnet.h"

namespace {

std::vector<std::string> split(const std::string& bytes, char separator, size_t parts) {
  std::vector<std::string> out(parts);
  size_t at = 0;
  for (size_t i = 0; i < parts; ++i) {
    const size_t end = i + 1 < parts ? bytes.find(separator, at) : std::string::npos;
    out[i] = bytes.substr(std::min(at, bytes.size()), end == std::string::npos ? std::string::npos : end - at);
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return out;
}

const std::string& folder() {
  static const std::string dir = [] {
    const std::string d = (std::filesystem::temp_directory_path() / ("pcmdm-fuzz-wordnet-" + std::to_string(getpid()))).string();
    std::filesystem::create_directories(d);
    for (const char* pos : {"noun", "verb", "adj", "adv"})
      for (const char* kind : {"index.", "data."}) std::ofstream(d + "/" + kind + pos, std::ios::binary);
    return d;
  }();
  return dir;
}

void write(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return pcmdm::fuzz::run(data, size, [](const std::string& bytes) {
    const std::vector<std::string> part = split(bytes, '\x01', 4);
    const std::string& dir = folder();
    write(dir + "/index.verb", part[1]);
    write(dir + "/verb.exc", part[2]);
    write(dir + "/data.verb", part[3]);
    const pcmdm::WordNet wn = pcmdm::WordNet::open(dir);
    for (pcmdm::WordPos pos : pcmdm::kAllWordPos) {
      wn.tagged_senses(part[0], pos);
      for (const std::string& base : wn.base_forms(part[0], pos)) wn.has(base, pos);
      for (int64_t offset : wn.senses(part[0], pos)) {
        try {
          wn.synset(pos, offset);
        } catch (const pcmdm::Error& e) {  // an offset that starts no synset: refused, and the next one tried
          if (e.kind() != pcmdm::ErrorKind::BadInput) throw;
        }
      }
    }
  });
}
