#include "sampling/prompt.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "util/error.h"

namespace pcmdm {
namespace {

void check_prompt(const Prompt& p, const std::string& where) {
  check_input(p.text.size() <= kMaxPromptChars, where,
              "prompt longer than " + std::to_string(kMaxPromptChars) + " characters");
  check_input(std::isfinite(p.seconds) && p.seconds > 0 && p.seconds <= kMaxPromptSeconds, where,
              "seconds must be a positive number of at most " + std::to_string(int(kMaxPromptSeconds)));
}

}  // namespace

Prompt parse_prompt_argument(const std::string& arg) {
  const auto colon = arg.rfind(':');
  check_input(colon != std::string::npos, "--prompt '" + arg + "'",
              "expected \"text:seconds\", e.g. \"walk forward:3\"");
  Prompt p;
  p.text = arg.substr(0, colon);
  const std::string secs = arg.substr(colon + 1);
  try {
    size_t used = 0;
    p.seconds = std::stod(secs, &used);
    check_input(used == secs.size(), "--prompt '" + arg + "'", "seconds '" + secs + "' is not a number");
  } catch (const std::logic_error&) {
    fail_input("--prompt '" + arg + "'", "seconds '" + secs + "' is not a number");
  }
  check_prompt(p, "--prompt '" + arg + "'");
  return p;
}

std::vector<Prompt> parse_prompts_json(const std::string& json_text, const std::string& where) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {  // also out_of_range: "1e999"
    fail_input(where, std::string("not valid JSON: ") + e.what());
  }
  check_input(j.is_array(), where, "expected a JSON array of {\"text\", \"seconds\"} objects");
  check_input(j.size() <= kMaxPromptsPerStream, where,
              "more than " + std::to_string(kMaxPromptsPerStream) + " prompts");
  std::vector<Prompt> prompts;
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string at = where + ": prompt " + std::to_string(i + 1);
    const auto& e = j[i];
    check_input(e.is_object() && e.contains("text") && e["text"].is_string(), at, "needs a string \"text\"");
    check_input(e.contains("seconds") && e["seconds"].is_number(), at, "needs a number \"seconds\"");
    Prompt p{e["text"].get<std::string>(), e["seconds"].get<double>()};
    check_prompt(p, at);
    prompts.push_back(p);
  }
  return prompts;
}

}  // namespace pcmdm
