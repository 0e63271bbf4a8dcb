// The server reads everyday words as `pcmdm generate` does and returns how it read them with the
// motion; /api/model carries the model card the viewer shows under "Words the model knows".
#include <gtest/gtest.h>

#include <filesystem>

#include "serve_fixture.h"
#include "text/wordnet.h"

namespace pcmdm::testing {
namespace {

using nlohmann::json;

class ServeWordsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(WordNet::default_dir() + "/index.verb"))
      GTEST_SKIP() << "no WordNet (apt-get install wordnet-base)";
  }
  LiveServer s;
};

json prompts(const std::string& text) { return json::array({{{"text", text}, {"seconds", 1.0}}}); }

TEST_F(ServeWordsTest, GenerateReturnsHowEverydayWordsWereRead) {
  const Reply r = s.post("/api/generate", json{{"prompts", prompts("stroll forward")}});
  ASSERT_EQ(r.status, 200) << r.text;
  ASSERT_TRUE(r.json.contains("notices")) << r.text.substr(0, 300);
  EXPECT_EQ(r.json["notices"][0].get<std::string>().rfind("prompt 1: 'stroll' read as 'walk'", 0), 0u)
      << r.json["notices"];
  EXPECT_EQ(r.json["segments"][0]["text"], "stroll forward");  // the user's words, as typed
}

TEST_F(ServeWordsTest, PromptsNamingNothingTheModelCanDoAre400WithItsActions) {
  const Reply r = s.post("/api/generate", json{{"prompts", prompts("sneeze")}});
  EXPECT_EQ(r.status, 400);
  const std::string e = r.json.value("error", "");
  EXPECT_NE(e.find("'sneeze'"), std::string::npos) << e;
  EXPECT_NE(e.find("actions: "), std::string::npos) << e;
  const Reply strict = s.post("/api/generate", json{{"prompts", prompts("stroll forward")}, {"strict_words", true}});
  EXPECT_EQ(strict.status, 400);
  EXPECT_NE(strict.json.value("error", "").find("unknown words"), std::string::npos) << strict.text;
}

TEST_F(ServeWordsTest, SessionAppendsReadWordsTooAndModelInfoCarriesTheCard) {
  const std::string id = s.new_session();
  const Reply r = s.post("/api/sessions/" + id + "/prompts", json{{"text", "stroll forward"}, {"seconds", 1.0}});
  ASSERT_EQ(r.status, 200) << r.text.substr(0, 300);
  ASSERT_TRUE(r.json.contains("notices"));
  EXPECT_NE(r.json["notices"][0].get<std::string>().find("'stroll' read as 'walk'"), std::string::npos);
  const Reply m = s.get("/api/model");
  ASSERT_EQ(m.status, 200);
  const auto actions = m.json["card"]["text_encoder"]["actions"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(actions.begin(), actions.end(), "walk"), actions.end()) << m.json["card"];
  EXPECT_EQ(m.json["card"]["segments"]["max_frames"], m.json["max_frames"]);
}

}  // namespace
}  // namespace pcmdm::testing
