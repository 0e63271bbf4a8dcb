#include "serve/api_requests.h"

#include "export/motion_files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>

#include "util/error.h"

namespace pcmdm {
namespace {

using nlohmann::json;

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// A JSON object body whose fields are read once each, with types and ranges checked.
class Body {
 public:
  Body(const std::string& text, std::vector<std::string> fields, bool empty_is_object) : fields_(std::move(fields)) {
    if (empty_is_object && text.find_first_not_of(" \t\r\n") == std::string::npos) {
      j_ = json::object();
      return;
    }
    j_ = json::parse(text, nullptr, /*allow_exceptions=*/false);
    check_input(!j_.is_discarded(), "request body", "not valid JSON");
    check_input(j_.is_object(), "request body", "expected a JSON object");
    for (const auto& [key, value] : j_.items())
      check_input(std::find(fields_.begin(), fields_.end(), key) != fields_.end(), "request body",
                  "unknown field \"" + key + "\" (expected " + joined(fields_) + ")");
  }
  const json& value() const { return j_; }

  bool has(const std::string& key) const { return j_.contains(key) && !j_[key].is_null(); }

  int64_t integer(const std::string& key, int64_t fallback, int64_t lo, int64_t hi) const {
    if (!has(key)) return fallback;
    const json& v = j_[key];
    const std::string range = "between " + std::to_string(lo) + " and " + std::to_string(hi);
    check_input(v.is_number_integer(), where(key), "must be an integer " + range);
    if (v.is_number_unsigned()) {
      check_input(v.get<uint64_t>() <= uint64_t(hi), where(key), "must be an integer " + range);
      return int64_t(v.get<uint64_t>());
    }
    const int64_t x = v.get<int64_t>();
    check_input(x >= lo && x <= hi, where(key), "must be an integer " + range);
    return x;
  }

  double number(const std::string& key, double fallback, double lo, double hi) const {
    if (!has(key)) return fallback;
    const json& v = j_[key];
    char range[96];
    std::snprintf(range, sizeof range, "must be a number between %g and %g", lo, hi);
    check_input(v.is_number(), where(key), range);
    const double x = v.get<double>();
    check_input(std::isfinite(x) && x >= lo && x <= hi, where(key), range);
    return x;
  }

  bool boolean(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    check_input(j_[key].is_boolean(), where(key), "must be true or false");
    return j_[key].get<bool>();
  }

  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed) const {
    if (!has(key)) return fallback;
    const json& v = j_[key];
    check_input(v.is_string(), where(key), "must be one of " + joined(allowed));
    const std::string s = v.get<std::string>();
    check_input(std::find(allowed.begin(), allowed.end(), s) != allowed.end(), where(key),
                "unknown value \"" + s + "\" (expected one of " + joined(allowed) + ")");
    return s;
  }

  uint64_t seed(uint64_t fallback) const {
    if (!has("seed")) return fallback;
    const json& v = j_["seed"];
    check_input(v.is_number_unsigned() || (v.is_number_integer() && v.get<int64_t>() >= 0), where("seed"),
                "must be a non-negative integer");
    return v.get<uint64_t>();
  }

 private:
  static std::string where(const std::string& key) { return "field \"" + key + "\""; }
  json j_;
  std::vector<std::string> fields_;
};

Prompt prompt_from_json(const json& e, const std::string& where, const ServeLimits& limits) {
  check_input(e.is_object(), where, "expected an object {\"text\": \"...\", \"seconds\": 2}");
  for (const auto& [key, value] : e.items())
    check_input(key == "text" || key == "seconds", where, "unknown field \"" + key + "\" (expected text, seconds)");
  check_input(e.contains("text") && e["text"].is_string(), where, "needs a string \"text\"");
  check_input(e.contains("seconds") && e["seconds"].is_number(), where, "needs a number \"seconds\"");
  Prompt p{e["text"].get<std::string>(), e["seconds"].get<double>()};
  check_input(p.text.find_first_not_of(" \t\r\n") != std::string::npos, where, "empty prompt text");
  check_input(p.text.size() <= limits.max_prompt_chars, where,
              "prompt text longer than " + std::to_string(limits.max_prompt_chars) + " characters");
  char most[32];
  std::snprintf(most, sizeof most, "%g", limits.max_prompt_seconds);
  check_input(std::isfinite(p.seconds) && p.seconds > 0 && p.seconds <= limits.max_prompt_seconds, where,
              std::string("\"seconds\" must be a positive number of at most ") + most + " (this server's limit)");
  return p;
}

}  // namespace

GenerateRequest parse_generate_request(const std::string& body, const ServeLimits& limits, uint64_t default_seed,
                                       const std::vector<SamplerInfo>& samplers) {
  Body b(body,
         {"prompts", "sampler", "steps", "ddim", "seed", "guidance", "transition_frames", "inpaint_frames", "format",
          "strict_words"},
         false);
  GenerateRequest r;
  const json& j = b.value();
  check_input(j.contains("prompts") && j["prompts"].is_array(), "field \"prompts\"",
              "needs an array of {\"text\", \"seconds\"} objects");
  const json& prompts = j["prompts"];
  check_input(!prompts.empty(), "field \"prompts\"", "at least one prompt is needed");
  check_input(prompts.size() <= size_t(limits.max_prompts_per_request), "field \"prompts\"",
              "more than " + std::to_string(limits.max_prompts_per_request) + " prompts in one request");
  for (size_t i = 0; i < prompts.size(); ++i)
    r.prompts.push_back(prompt_from_json(prompts[i], "prompt " + std::to_string(i + 1), limits));
  r.options.sampler = b.choice("sampler", "compositional", names_of(samplers));
  r.options.steps = int(b.integer("steps", limits.default_steps, limits.min_steps, limits.max_steps));
  r.options.ddim = b.boolean("ddim", false);
  r.options.guidance_scale = b.number("guidance", 2.0, 0.0, 20.0);
  r.options.seed = b.seed(default_seed);
  r.options.sampler_options.transition_frames = int(b.integer("transition_frames", 2, 0, limits.max_transition_frames));
  r.options.sampler_options.inpaint_frames = int(b.integer("inpaint_frames", 2, 1, limits.max_inpaint_frames));
  std::vector<std::string> formats = {"json"};
  for (const MotionFormat& f : motion_formats()) formats.push_back(f.name);
  r.format = b.choice("format", "json", formats);
  r.options.strict_words = b.boolean("strict_words", false);
  return r;
}

SessionSettings parse_session_request(const std::string& body, const ServeLimits& limits, uint64_t default_seed,
                                      const std::vector<SamplerInfo>& samplers) {
  Body b(body, {"sampler", "steps", "ddim", "seed", "guidance", "inpaint_frames", "revise_frames"}, true);
  SessionSettings s;
  if (b.has("sampler") && b.value()["sampler"].is_string())
    for (const SamplerInfo& info : samplers)
      if (info.name == b.value()["sampler"] && !info.streams) fail_input("field \"sampler\"", info.why_not_streams);
  s.sampler = b.choice("sampler", s.sampler, names_of(samplers, true));
  s.steps = int(b.integer("steps", limits.default_steps, limits.min_steps, limits.max_steps));
  s.ddim = b.boolean("ddim", false);
  s.guidance_scale = b.number("guidance", 2.0, 0.0, 20.0);
  s.seed = b.seed(default_seed);
  s.inpaint_frames = int(b.integer("inpaint_frames", s.sampler == "inpainting" ? 2 : 0,
                                   s.sampler == "inpainting" ? 1 : 0, limits.max_inpaint_frames));
  check_input(s.sampler == "inpainting" || s.inpaint_frames == 0, "field \"inpaint_frames\"",
              "only the inpainting sampler inpaints frames (give 0 or leave it out)");
  s.revise_frames = int(b.integer("revise_frames", 0, 0, limits.max_transition_frames));
  return s;
}

Prompt parse_prompt_request(const std::string& body, const ServeLimits& limits) {
  const json j = json::parse(body, nullptr, false);
  check_input(!j.is_discarded(), "request body", "not valid JSON");
  return prompt_from_json(j, "request body", limits);
}

}  // namespace pcmdm
