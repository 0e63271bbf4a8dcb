#include "sampling/prompt.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "util/error.h"

namespace pcmdm {
namespace {

std::string bad_input_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    return e.what();
  }
  ADD_FAILURE() << "no error thrown";
  return "";
}

TEST(Prompt, ArgumentsAndJsonGiveTextAndSeconds) {
  const Prompt p = parse_prompt_argument("walk: forward:2.5");
  EXPECT_EQ(p.text, "walk: forward");
  EXPECT_DOUBLE_EQ(p.seconds, 2.5);
  const auto stream =
      parse_prompts_json(R"([{"text": "walk", "seconds": 3}, {"text": "bow", "seconds": 1}])", "s.json");
  ASSERT_EQ(stream.size(), 2u);
  EXPECT_EQ(stream[1].text, "bow");
}

// Size limits: a prompt may not ask for hours of motion or kilobytes of text before any model
// sees it (the model narrows the length further).
TEST(Prompt, SecondsAndTextLengthAreBounded) {
  EXPECT_NE(bad_input_message([] { parse_prompt_argument("walk:1e300"); }).find("at most 3600"), std::string::npos);
  EXPECT_NE(bad_input_message([] { parse_prompt_argument("walk:1e999"); }).find("not a number"), std::string::npos);
  EXPECT_NE(bad_input_message([] { parse_prompt_argument(std::string(501, 'a') + ":2"); }).find("500"),
            std::string::npos);
  EXPECT_NE(bad_input_message([] {
              parse_prompts_json(R"([{"text": "walk", "seconds": 4000}])", "s.json");
            }).find("s.json: prompt 1"),
            std::string::npos);
  EXPECT_NE(bad_input_message([] { parse_prompts_json("[" + std::string(10000, '['), "deep.json"); }).find("deep.json"),
            std::string::npos);
}

// Fuzz finding (fuzz_prompt_json): a number too large for a double ("66e666666") made
// nlohmann::json throw out_of_range, not parse_error; it escaped as an internal error (exit 1).
TEST(Prompt, NumberTooLargeForADoubleIsBadInput) {
  EXPECT_NE(bad_input_message([] {
              parse_prompts_json("       66e666666 \"wa[{v\"e     ", "p.json");
            }).find("p.json: not valid JSON"),
            std::string::npos);
  EXPECT_NE(
      bad_input_message([] { parse_prompts_json(R"([{"text": "walk", "seconds": 1e999}])", "p.json"); }).find("p.json"),
      std::string::npos);
}

}  // namespace
}  // namespace pcmdm
