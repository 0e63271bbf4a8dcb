// The request parsers on their own (the HTTP round trips are in limits_test.cpp).
#include "serve/api_requests.h"

#include <gtest/gtest.h>

#include "sampling/sampler_registry.h"
#include "util/error.h"

namespace pcmdm {
namespace {

TEST(ApiRequests, GenerateRequestTakesEveryField) {
  const GenerateRequest r = parse_generate_request(
      R"({"prompts": [{"text": "walk", "seconds": 2}], "sampler": "inpainting", "steps": 20, "ddim": true,
          "seed": 9, "guidance": 3, "transition_frames": 4, "inpaint_frames": 3, "format": "bvh"})",
      ServeLimits{}, 1, sampler_catalogue());
  ASSERT_EQ(r.prompts.size(), 1u);
  EXPECT_EQ(r.options.sampler, "inpainting");
  EXPECT_EQ(r.options.steps, 20);
  EXPECT_TRUE(r.options.ddim);
  EXPECT_EQ(r.options.seed, 9u);
  EXPECT_EQ(r.options.sampler_options.inpaint_frames, 3);
  EXPECT_EQ(r.format, "bvh");
}

// Size limits: "seconds" is bounded before any model sees it (1e308 s would otherwise reach the
// frame count arithmetic).
TEST(ApiRequests, HugeSecondsAreRefused) {
  ServeLimits hour;
  hour.max_prompt_seconds = 3600;
  for (const char* body : {R"({"text": "walk", "seconds": 1e308})", R"({"text": "walk", "seconds": 3601})"}) {
    try {
      parse_prompt_request(body, hour);
      ADD_FAILURE() << body;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      EXPECT_NE(std::string(e.what()).find("at most 3600"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(parse_prompt_request(R"({"text": "walk", "seconds": 3600})", hour).seconds, 3600);
  EXPECT_THROW(parse_prompt_request(R"({"text": "walk", "seconds": 601})", ServeLimits{}), Error);  // default 600
  EXPECT_EQ(parse_prompt_request(R"({"text": "walk", "seconds": 20})", ServeLimits{}).seconds, 20);
}

}  // namespace
}  // namespace pcmdm
