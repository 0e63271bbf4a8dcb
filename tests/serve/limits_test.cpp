// Every limit and every malformed request gets a 4xx JSON error naming the problem, and the
// server keeps serving afterwards.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "serve_fixture.h"
#include "util/error.h"

namespace pcmdm::testing {
namespace {

using nlohmann::json;

json one_prompt(const std::string& text = "walk forward", double seconds = 1.0) {
  return json::array({{{"text", text}, {"seconds", seconds}}});
}

// The reply is `status` with a JSON {"error": "..."} containing `words`.
void expect_error(const Reply& r, int status, const std::string& words) {
  EXPECT_EQ(r.status, status) << r.text;
  ASSERT_TRUE(r.json.is_object()) << "not JSON: " << r.text;
  ASSERT_TRUE(r.json.contains("error")) << r.text;
  EXPECT_NE(r.json["error"].get<std::string>().find(words), std::string::npos) << r.json["error"];
}

class ServeLimitsTest : public ::testing::Test {
 protected:
  LiveServer s;
  void TearDown() override { EXPECT_EQ(s.get("/api/health").status, 200) << "the server stopped answering"; }
};

TEST_F(ServeLimitsTest, MalformedBodiesAre400) {
  expect_error(s.post("/api/generate", std::string("")), 400, "not valid JSON");
  expect_error(s.post("/api/generate", std::string("{\"prompts\": [")), 400, "not valid JSON");
  expect_error(s.post("/api/generate", std::string("[1, 2]")), 400, "expected a JSON object");
  expect_error(s.post("/api/generate", std::string("null")), 400, "expected a JSON object");
  expect_error(s.post("/api/generate", std::string("{\"prompts\": \"walk\"}")), 400, "\"prompts\"");
  expect_error(s.post("/api/generate", std::string("{\"prompts\": [\"\xff\xfe\"]}")), 400, "not valid JSON");
  expect_error(s.post("/api/sessions", std::string("{\"seed\": ")), 400, "not valid JSON");
}

TEST_F(ServeLimitsTest, DeeplyNestedJsonIsRefusedWithoutACrash) {
  const std::string deep = std::string(30000, '[') + std::string(30000, ']');
  expect_error(s.post("/api/generate", deep), 400, "expected a JSON object");
}

TEST_F(ServeLimitsTest, WrongTypesAndValuesNameTheField) {
  expect_error(s.post("/api/generate", json{{"prompts", json::array({{{"text", 5}, {"seconds", 1}}})}}), 400,
               "needs a string \"text\"");
  expect_error(s.post("/api/generate", json{{"prompts", json::array({{{"text", "jump"}, {"seconds", "1"}}})}}), 400,
               "needs a number \"seconds\"");
  expect_error(s.post("/api/generate", json{{"prompts", one_prompt()}, {"steps", 5.5}}), 400, "field \"steps\"");
  expect_error(s.post("/api/generate", json{{"prompts", one_prompt()}, {"steps", "5"}}), 400, "field \"steps\"");
  expect_error(s.post("/api/generate", json{{"prompts", one_prompt()}, {"seed", -1}}), 400, "field \"seed\"");
  expect_error(s.post("/api/generate", json{{"prompts", one_prompt()}, {"guidance", 50}}), 400, "field \"guidance\"");
  expect_error(s.post("/api/generate", json{{"prompts", one_prompt()}, {"sampler", "magic"}}), 400,
               "unknown value \"magic\"");
  expect_error(s.post("/api/generate", json{{"prompts", one_prompt()}, {"format", "fbx"}}), 400, "field \"format\"");
  expect_error(s.post("/api/generate", json{{"prompts", one_prompt()}, {"stepz", 5}}), 400, "unknown field \"stepz\"");
  expect_error(
      s.post("/api/generate", json{{"prompts", one_prompt()}, {"sampler", "compositional"}, {"transition_frames", 3}}),
      400, "even");
  expect_error(s.post("/api/sessions", json{{"sampler", "compositional"}}), 400, "POST /api/generate");
  expect_error(s.post("/api/sessions", json{{"sampler", "autoregressive"}, {"inpaint_frames", 2}}), 400,
               "only the inpainting sampler");
}

TEST_F(ServeLimitsTest, StepsOutsideTheRangeAre400) {
  expect_error(s.post("/api/generate", json{{"prompts", one_prompt()}, {"steps", 0}}), 400, "between 1 and 1000");
  expect_error(s.post("/api/generate", json{{"prompts", one_prompt()}, {"steps", 1001}}), 400, "between 1 and 1000");
  expect_error(s.post("/api/sessions", json{{"steps", 100000000000LL}}), 400, "between 1 and 1000");
}

TEST_F(ServeLimitsTest, PromptsTheModelCannotTakeAre400) {
  // strict_words: the closed vocabulary itself (without it, WordNet reads everyday words).
  expect_error(s.post("/api/generate", json{{"prompts", one_prompt("walk backwards quickly")}, {"strict_words", true}}),
               400, "backwards");
  expect_error(s.post("/api/generate", json{{"prompts", one_prompt("walk forward", 601)}}), 400,
               "at most 600 (this server's limit)");
  expect_error(s.post("/api/generate", json{{"prompts", one_prompt("walk forward", 0.2)}}), 400,
               "outside what the model can generate (0.50 to 3600 s)");
  expect_error(s.post("/api/generate", json{{"prompts", one_prompt("walk forward", 0)}}), 400, "positive");
  expect_error(s.post("/api/generate", json{{"prompts", one_prompt("   ")}}), 400, "empty prompt");
  expect_error(s.post("/api/generate", json{{"prompts", one_prompt(std::string(301, 'a'))}}), 400,
               "longer than 300 characters");
  expect_error(s.post("/api/generate", json{{"prompts", json::array()}}), 400, "at least one prompt");
  json many = json::array();
  for (int i = 0; i < 17; ++i) many.push_back({{"text", "jump"}, {"seconds", 0.5}});
  expect_error(s.post("/api/generate", json{{"prompts", many}}), 400, "more than 16 prompts");
}

TEST_F(ServeLimitsTest, BodiesOverTheLimitAre413) {
  const std::string big = "{\"prompts\": [], \"pad\": \"" + std::string(70 * 1024, 'x') + "\"}";
  expect_error(s.post("/api/generate", big), 413, "larger than 65536 bytes");
}

TEST_F(ServeLimitsTest, UnknownEndpointsAre404Json) {
  expect_error(s.get("/api/nothing"), 404, "no such endpoint: GET /api/nothing");
}

TEST_F(ServeLimitsTest, SessionPromptsAreCheckedBeforeAnyWork) {
  const std::string id = s.new_session();
  const std::string path = "/api/sessions/" + id + "/prompts";
  expect_error(s.post(path, json{{"text", "sneeze"}, {"seconds", 1}}), 400, "sneeze");  // nothing it can do
  expect_error(s.post(path, json{{"text", "jump"}, {"seconds", 601}}), 400, "at most 600");
  expect_error(s.post(path, json{{"text", "jump"}, {"seconds", 0.1}}), 400, "outside what the model can generate");
  expect_error(s.post(path, json{{"text", "jump"}, {"seconds", 1}, {"speed", 2}}), 400, "unknown field \"speed\"");
  expect_error(s.post(path, std::string("not json")), 400, "not valid JSON");
  Reply r = s.get("/api/sessions/" + id);
  EXPECT_EQ(r.json["n_frames"], 0);  // nothing was appended
}

TEST_F(ServeLimitsTest, SegmentsPerSessionAreCapped) {
  const std::string id = s.new_session();
  const std::string path = "/api/sessions/" + id + "/prompts";
  for (int i = 0; i < 3; ++i) ASSERT_EQ(s.post(path, json{{"text", "jump"}, {"seconds", 0.5}}).status, 200);
  expect_error(s.post(path, json{{"text", "jump"}, {"seconds", 0.5}}), 409, "already has 3 segments");
}

TEST(ServeLimitsOwnServer, SessionsAreCappedWith429) {
  ServeLimits l = test_limits();
  l.max_sessions = 2;
  LiveServer s(l);
  s.new_session();
  s.new_session();
  expect_error(s.post("/api/sessions", json::object()), 429, "too many open sessions");
}

TEST(ServeLimitsOwnServer, APortInUseIsAClearError) {
  LiveServer s;
  ServeOptions o;
  o.port = s.port();
  MotionServer second(loaded_tiny_model(), o);
  try {
    second.bind();
    FAIL() << "a second server could bind port " << s.port();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(s.port())), std::string::npos) << e.what();
  }
}

TEST(ServeLimitsOwnServer, IdleSessionsExpire) {
  ServeLimits l = test_limits();
  l.session_idle_seconds = 0.2;
  LiveServer s(l);
  const std::string id = s.new_session();
  EXPECT_EQ(s.get("/api/sessions/" + id).status, 200);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  expect_error(s.get("/api/sessions/" + id), 404, "unknown or expired session");
}

// Waits until the server reports a generation running (the slow request has its turn).
void wait_until_running(LiveServer& s) {
  // A deadline, not a count of polls: on a loaded CI machine the worker's request can take seconds
  // to reach the server.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    Reply h = s.get("/api/health");
    if (h.json.is_object() && h.json["running"] == 1) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  FAIL() << "the slow generation never started within 120 s";
}

json slow_request() {
  json prompts = json::array();
  for (int i = 0; i < 2; ++i) prompts.push_back({{"text", "a person runs in a circle"}, {"seconds", 2}});
  return {{"prompts", prompts}, {"steps", 500}, {"sampler", "inpainting"}};
}

TEST(ServeLimitsOwnServer, GenerationsBeyondTheQueueAre503) {
  ServeLimits l = test_limits();
  l.max_running_jobs = 1;
  l.max_queued_jobs = 0;
  LiveServer s(l);
  Reply slow;
  std::thread worker([&] { slow = s.post("/api/generate", slow_request()); });
  wait_until_running(s);
  const Reply busy = s.post("/api/generate", json{{"prompts", one_prompt()}});
  expect_error(busy, 503, "the server is busy");
  EXPECT_EQ(busy.header("Retry-After"), "1");  // a full server says when to come back
  const std::string id = s.new_session();
  const Reply busy_append = s.post("/api/sessions/" + id + "/prompts", json{{"text", "jump"}, {"seconds", 1}});
  expect_error(busy_append, 503, "busy");
  EXPECT_EQ(busy_append.header("Retry-After"), "1");
  worker.join();
  EXPECT_EQ(slow.status, 200);
  EXPECT_EQ(s.post("/api/generate", json{{"prompts", one_prompt()}}).status, 200);  // free again
}

TEST(ServeLimitsOwnServer, AQueuedGenerationThatGetsNoTurnInTimeIs503) {
  // Admitted to the queue behind a long generation, it gives up after --queue-wait instead of
  // keeping its client waiting for as long as the one ahead takes.
  ServeLimits l = test_limits();
  l.max_running_jobs = 1;
  l.max_queued_jobs = 1;
  l.max_queue_wait_seconds = 0.05;
  LiveServer s(l);
  Reply slow;
  std::thread worker([&] { slow = s.post("/api/generate", slow_request()); });
  wait_until_running(s);
  const Reply queued = s.post("/api/generate", json{{"prompts", one_prompt()}});
  expect_error(queued, 503, "no turn for this generation within 0.05 s");
  EXPECT_EQ(queued.header("Retry-After"), "1");
  const std::string id = s.new_session();
  const Reply append = s.post("/api/sessions/" + id + "/prompts", json{{"text", "jump"}, {"seconds", 1}});
  expect_error(append, 503, "no turn");
  worker.join();
  EXPECT_EQ(slow.status, 200);
  EXPECT_EQ(s.get("/api/sessions/" + id).json["n_frames"], 0);  // nothing was appended
}

TEST(ServeLimitsOwnServer, OneAppendAtATimePerSession) {
  LiveServer s;
  const std::string id = s.new_session({{"steps", 500}});
  const std::string path = "/api/sessions/" + id + "/prompts";
  Reply slow;
  std::thread worker([&] { slow = s.post(path, json{{"text", "a person runs in a circle"}, {"seconds", 2}}); });
  wait_until_running(s);
  expect_error(s.post(path, json{{"text", "jump"}, {"seconds", 1}}), 409, "still generating");
  worker.join();
  EXPECT_EQ(slow.status, 200);
}

}  // namespace
}  // namespace pcmdm::testing
