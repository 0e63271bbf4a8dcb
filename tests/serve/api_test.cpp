// The HTTP API against a real server on loopback: generation, streaming sessions, events.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <sstream>
#include <thread>

#include "motion/motion.h"
#include "sampling/stream_generator.h"
#include "serve_fixture.h"
#include "tiny_model.h"

namespace pcmdm::testing {
namespace {

using nlohmann::json;

json two_prompts() {
  return json::array({{{"text", "walk forward"}, {"seconds", 1.0}}, {{"text", "turn left"}, {"seconds", 0.8}}});
}

double joint(const json& doc, int frame, int j, int axis) { return doc["joints"][frame][j][axis].get<double>(); }

// Joint positions [T, J, 3] of a document, flattened.
std::vector<double> flat_joints(const json& doc) {
  std::vector<double> v;
  for (const auto& frame : doc["joints"])
    for (const auto& p : frame)
      for (const auto& c : p) v.push_back(c.get<double>());
  return v;
}

double max_difference(const std::vector<double>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  double m = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// What `generate_stream` gives for the same prompts and settings without the server.
GeneratedMotion generate_locally(const std::string& sampler, int steps, uint64_t seed,
                                 const std::vector<Prompt>& prompts) {
  GenerationOptions o;
  o.sampler = sampler;
  o.steps = steps;
  o.seed = seed;
  return generate_stream(loaded_tiny_model(), prompts, o);
}

TEST(ServeGenerate, ReturnsTheWholeStreamAsJointsPerFrame) {
  LiveServer s;
  Reply r = s.post("/api/generate", json{{"prompts", two_prompts()}, {"sampler", "compositional"}, {"seed", 1}});
  ASSERT_EQ(r.status, 200) << r.text;
  const json& d = r.json;
  EXPECT_EQ(d["fps"], 30.0);
  EXPECT_EQ(d["n_frames"], 30 + 24);
  EXPECT_EQ(d["n_joints"], 22);
  EXPECT_EQ(d["joints"].size(), 54u);
  EXPECT_EQ(d["joints"][0].size(), 22u);
  EXPECT_EQ(d["parents"][0], -1);
  EXPECT_EQ(d["segments"][1]["first_frame"], 30);
  EXPECT_EQ(d["segments"][1]["n_frames"], 24);
  EXPECT_EQ(d["segments"][1]["text"], "turn left");
  EXPECT_EQ(d["steps"], 5);  // the server's default in these tests
}

TEST(ServeGenerate, JointsKeepTheSkeletonsBoneLengths) {
  LiveServer s;
  Reply r = s.post("/api/generate", json{{"prompts", two_prompts()}, {"sampler", "inpainting"}, {"seed", 2}});
  ASSERT_EQ(r.status, 200) << r.text;
  const Skeleton sk = Skeleton::smpl_neutral();  // metres
  for (int t : {0, 29, 30, 53}) {
    for (int j = 1; j < sk.n_joints(); ++j) {
      const int p = sk.parents[j];
      double d2 = 0, rest2 = 0;
      for (int a = 0; a < 3; ++a) {
        const double d = joint(r.json, t, j, a) - joint(r.json, t, p, a);
        d2 += d * d;
        rest2 += sk.offsets[j][a] * sk.offsets[j][a];
      }
      EXPECT_NEAR(std::sqrt(d2), std::sqrt(rest2), 2e-4) << "frame " << t << " joint " << sk.names[j];
    }
  }
}

TEST(ServeGenerate, EqualsGenerateStreamForTheSameSeed) {
  LiveServer s;
  Reply r = s.post("/api/generate",
                   json{{"prompts", two_prompts()}, {"sampler", "autoregressive"}, {"seed", 11}, {"steps", 4}});
  ASSERT_EQ(r.status, 200) << r.text;
  const GeneratedMotion g = generate_locally("autoregressive", 4, 11, {{"walk forward", 1.0}, {"turn left", 0.8}});
  EXPECT_LT(max_difference(flat_joints(r.json), g.joints), 5.1e-5);  // the reply rounds to 0.1 mm
}

TEST(ServeGenerate, ALongPromptIsGeneratedAsWindowsOfItsText) {
  LiveServer s;
  const json prompts =
      json::array({{{"text", "walk forward"}, {"seconds", 5.0}}, {{"text", "turn left"}, {"seconds", 0.8}}});
  Reply r = s.post("/api/generate", json{{"prompts", prompts}, {"sampler", "compositional"}, {"seed", 3}});
  ASSERT_EQ(r.status, 200) << r.text;
  EXPECT_EQ(r.json["n_frames"], 150 + 24);
  ASSERT_EQ(r.json["segments"].size(), 2u);
  EXPECT_EQ(r.json["segments"][0]["windows"], 3);
  EXPECT_EQ(r.json["segments"][1]["first_frame"], 150);
  const GeneratedMotion g = generate_locally("compositional", 5, 3, {{"walk forward", 5.0}, {"turn left", 0.8}});
  EXPECT_LT(max_difference(flat_joints(r.json), g.joints), 5.1e-5);
}

TEST(ServeGenerate, BvhFormatIsAnAttachmentWithOneLinePerFrame) {
  LiveServer s;
  Reply r = s.post("/api/generate", json{{"prompts", two_prompts()}, {"format", "bvh"}, {"seed", 1}});
  ASSERT_EQ(r.status, 200) << r.text;
  EXPECT_NE(r.header("Content-Disposition").find("attachment"), std::string::npos);
  ASSERT_EQ(r.text.rfind("HIERARCHY", 0), 0u);
  EXPECT_NE(r.text.find("Frames: 54"), std::string::npos);
  std::istringstream in(r.text.substr(r.text.find("Frame Time:")));
  std::string line;
  std::getline(in, line);
  int frames = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream values(line);
    int n = 0;
    double v;
    while (values >> v) ++n;
    EXPECT_EQ(n, 3 + 3 * 22) << "frame " << frames;
    ++frames;
  }
  EXPECT_EQ(frames, 54);
}

TEST(ServeSession, TwoAppendsContinueTheMotionAndEqualTheInpaintingSampler) {
  LiveServer s;
  const std::string id = s.new_session({{"seed", 9}, {"steps", 4}});
  ASSERT_FALSE(id.empty());
  Reply first = s.post("/api/sessions/" + id + "/prompts", json{{"text", "walk forward"}, {"seconds", 1.0}});
  ASSERT_EQ(first.status, 200) << first.text;
  EXPECT_EQ(first.json["n_frames"], 30);
  EXPECT_EQ(first.json["joints_from"], 0);
  Reply second = s.post("/api/sessions/" + id + "/prompts", json{{"text", "turn left"}, {"seconds", 0.8}});
  ASSERT_EQ(second.status, 200) << second.text;
  EXPECT_EQ(second.json["n_frames"], 54);
  EXPECT_EQ(second.json["joints_from"], 30);  // the first segment's frames did not change
  EXPECT_EQ(second.json["joints"].size(), 24u);
  const json& join = second.json["segments"][1]["join"];
  EXPECT_EQ(join["inpainted_frames"], 2);
  EXPECT_EQ(join["max_abs_difference"], 0.0);  // Eq. 8: the inpainted frames are the known ones

  Reply whole = s.get("/api/sessions/" + id);
  ASSERT_EQ(whole.status, 200);
  EXPECT_EQ(whole.json["joints"].size(), 54u);
  for (int t = 0; t < 30; ++t) EXPECT_EQ(whole.json["joints"][t], first.json["joints"][t]) << "frame " << t;

  const GeneratedMotion g = generate_locally("inpainting", 4, 9, {{"walk forward", 1.0}, {"turn left", 0.8}});
  EXPECT_LT(max_difference(flat_joints(whole.json), g.joints), 1e-4);
}

// A prompt longer than the trained 2 s: windows of the same text, continued one after the other as
// separate prompts are, so the session equals the inpainting sampler over the same long prompt.
TEST(ServeSession, ALongPromptIsSeveralWindowsAndEqualsTheInpaintingSampler) {
  LiveServer s;
  const std::string id = s.new_session({{"seed", 9}, {"steps", 4}});
  Reply first = s.post("/api/sessions/" + id + "/prompts", json{{"text", "walk forward"}, {"seconds", 5.0}});
  ASSERT_EQ(first.status, 200) << first.text;
  EXPECT_EQ(first.json["n_frames"], 150);
  ASSERT_EQ(first.json["segments"].size(), 1u);  // one entry per prompt
  EXPECT_EQ(first.json["segments"][0]["windows"], 3);
  Reply second = s.post("/api/sessions/" + id + "/prompts", json{{"text", "turn left"}, {"seconds", 0.8}});
  ASSERT_EQ(second.status, 200) << second.text;
  EXPECT_EQ(second.json["n_frames"], 174);
  EXPECT_EQ(second.json["segments"][1]["windows"], 1);
  EXPECT_EQ(second.json["segments"][1]["join"]["max_abs_difference"], 0.0);

  const GeneratedMotion g = generate_locally("inpainting", 4, 9, {{"walk forward", 5.0}, {"turn left", 0.8}});
  EXPECT_LT(max_difference(flat_joints(s.get("/api/sessions/" + id).json), g.joints), 1e-4);
}

TEST(ServeSession, RevisingChangesOnlyTheLastFramesOfThePreviousSegment) {
  LiveServer s;
  const std::string id = s.new_session({{"seed", 4}, {"revise_frames", 6}});
  ASSERT_EQ(s.post("/api/sessions/" + id + "/prompts", json{{"text", "walk forward"}, {"seconds", 1.0}}).status, 200);
  Reply before = s.get("/api/sessions/" + id);
  Reply second = s.post("/api/sessions/" + id + "/prompts", json{{"text", "jump"}, {"seconds", 0.6}});
  ASSERT_EQ(second.status, 200) << second.text;
  EXPECT_EQ(second.json["joints_from"], 24);
  EXPECT_EQ(second.json["n_frames"], 48);
  EXPECT_EQ(second.json["segments"][0]["n_frames"], 30);
  EXPECT_EQ(second.json["segments"][1]["join"]["revised_frames"], 6);
  Reply after = s.get("/api/sessions/" + id);
  for (int t = 0; t < 24; ++t) EXPECT_EQ(after.json["joints"][t], before.json["joints"][t]) << "frame " << t;
  EXPECT_NE(after.json["joints"][29], before.json["joints"][29]);
}

TEST(ServeSession, BvhHasTheWholeMotionAndIsRefusedBeforeAnyPrompt) {
  LiveServer s;
  const std::string id = s.new_session();
  Reply empty = s.get("/api/sessions/" + id + "/bvh");
  EXPECT_EQ(empty.status, 409);
  EXPECT_NE(empty.json.value("error", "").find("no motion yet"), std::string::npos);
  ASSERT_EQ(s.post("/api/sessions/" + id + "/prompts", json{{"text", "jump"}, {"seconds", 0.5}}).status, 200);
  ASSERT_EQ(s.post("/api/sessions/" + id + "/prompts", json{{"text", "sit down"}, {"seconds", 0.5}}).status, 200);
  Reply bvh = s.get("/api/sessions/" + id + "/bvh");
  ASSERT_EQ(bvh.status, 200);
  EXPECT_NE(bvh.text.find("Frames: 30"), std::string::npos);
}

TEST(ServeSession, EventsStreamProgressAndTheFinishedSegment) {
  LiveServer s;
  const std::string id = s.new_session({{"steps", 8}});
  std::atomic<bool> connected{false};
  std::string received;
  std::thread listener([&] {
    httplib::Client c("127.0.0.1", s.port());
    c.set_read_timeout(20, 0);
    c.Get(("/api/sessions/" + id + "/events").c_str(), [&](const char* data, size_t n) {
      received.append(data, n);
      connected = true;
      return received.find("event: segment") == std::string::npos;
    });
  });
  for (int i = 0; i < 2000 && !connected; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(connected);
  Reply r = s.post("/api/sessions/" + id + "/prompts", json{{"text", "walk forward"}, {"seconds", 1.0}});
  listener.join();
  ASSERT_EQ(r.status, 200) << r.text;
  EXPECT_NE(received.find("event: queued"), std::string::npos) << received;
  EXPECT_NE(received.find("data: {\"segment\":0,\"step\":1,\"total\":8}"), std::string::npos) << received;
  EXPECT_NE(received.find("data: {\"segment\":0,\"step\":8,\"total\":8}"), std::string::npos) << received;
  EXPECT_NE(received.find("event: segment"), std::string::npos) << received;
}

TEST(ServeSession, DeletedAndUnknownSessionsAre404) {
  LiveServer s;
  const std::string id = s.new_session();
  EXPECT_EQ(s.del("/api/sessions/" + id).status, 204);
  Reply gone = s.get("/api/sessions/" + id);
  EXPECT_EQ(gone.status, 404);
  EXPECT_NE(gone.json.value("error", "").find("unknown or expired session"), std::string::npos);
  EXPECT_EQ(s.post("/api/sessions/0123abcd/prompts", json{{"text", "jump"}, {"seconds", 1}}).status, 404);
  EXPECT_EQ(s.del("/api/sessions/0123abcd").status, 404);
}

TEST(ServeModel, DescribesLengthsVocabularyAndLimits) {
  LiveServer s;
  Reply r = s.get("/api/model");
  ASSERT_EQ(r.status, 200);
  EXPECT_DOUBLE_EQ(r.json["min_seconds"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(r.json["max_seconds"].get<double>(), 2.0);
  EXPECT_EQ(r.json["architecture"], "pcmdm");
  const auto words = r.json["vocabulary"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(words.begin(), words.end(), "walk"), words.end());
  EXPECT_EQ(r.json["limits"]["max_segments_per_session"], 3);
  EXPECT_EQ(r.json["limits"]["max_prompt_seconds"], 600.0);
}

TEST(ServeViewer, ServesTheBuiltPageAtTheRoot) {
  const std::string root = std::string(PCMDM_SOURCE_DIR) + "/web/dist";
  LiveServer s(test_limits(), root);
  Reply page = s.get("/");
  ASSERT_EQ(page.status, 200);
  EXPECT_NE(page.text.find("<canvas"), std::string::npos);
  Reply script = s.get("/viewer.js");
  EXPECT_EQ(script.status, 200);
  EXPECT_NE(script.header("Content-Type").find("javascript"), std::string::npos);
}

TEST(ServeViewer, WithoutWebRootTheRootSaysHowToGetTheViewer) {
  LiveServer s;
  Reply page = s.get("/");
  ASSERT_EQ(page.status, 200);
  EXPECT_NE(page.text.find("--web-root"), std::string::npos);
}

}  // namespace
}  // namespace pcmdm::testing
