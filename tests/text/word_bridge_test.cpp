// The word bridge on the shipped model's vocabulary (models/default) and the system's WordNet:
// everyday prompts get the reading a person means, and prompts naming nothing the model can do
// are refused with the short list of its actions and styles.
#include "text/word_bridge.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "util/atomic_file.h"
#include "util/error.h"

namespace pcmdm {
namespace {

struct ShippedWords {
  std::vector<std::string> vocabulary;
  std::shared_ptr<const WordNet> wordnet;
};

// Empty vocabulary when the shipped model or WordNet is missing (the tests skip).
ShippedWords shipped() {
  ShippedWords s;
  const std::string model = std::string(PCMDM_SOURCE_DIR) + "/models/default/model.json";
  if (!std::filesystem::exists(model) || !std::filesystem::exists(WordNet::default_dir() + "/index.verb")) return s;
  const auto j = nlohmann::json::parse(read_file(model));
  s.vocabulary = j.at("text_encoder").at("builtin").at("vocabulary").at("words").get<std::vector<std::string>>();
  s.wordnet = system_wordnet();
  return s;
}

#define REQUIRE_SHIPPED_WORDS(s)    \
  const ShippedWords s = shipped(); \
  if (s.vocabulary.empty()) GTEST_SKIP() << "needs models/default and WordNet (apt-get install wordnet-base)"

struct Case {
  const char* prompt;
  const char* reading;  // what the text encoder gets
  const char* notice;   // the start of the first notice; "" when the prompt is unchanged
};

TEST(WordBridge, EverydayPromptsGetTheReadingAPersonMeans) {
  REQUIRE_SHIPPED_WORDS(s);
  const WordBridge bridge(s.vocabulary, s.wordnet);
  const Case cases[] = {
      {"stroll", "walk", "'stroll' read as 'walk'"},
      {"jog", "run", "'jog' read as 'run'"},
      {"a person walks forward then waves", "a person walks forward waves", "'then' dropped"},
      {"a man strolls", "a person walks", "'man' read as 'person'"},
      {"sprint", "run", "'sprint' read as 'run'"},
      {"march", "walk", "'march' read as 'walk'"},
      {"tiptoe", "walk", "'tiptoe' read as 'walk'"},
      {"walking", "walk", "'walking' read as 'walk' (a form of it)"},
      {"ran", "run", "'ran' read as 'run'"},
      {"beckon", "wave", "'beckon' read as 'wave' (a synonym)"},
      {"waltz", "dance", "'waltz' read as 'dance'"},
      {"a cheerful person dances", "a happy person dances", "'cheerful' read as 'happy'"},
      {"a weary person walks", "a tired person walks", "'weary' read as 'tired'"},
      {"a kid runs", "a child runs", "'kid' read as 'child'"},
      {"lift the left hand", "raise the left hand", "'lift' read as 'raise'"},
      {"turn around", "turn", "'around' dropped"},
      {"walk slowly", "walk", "'slowly' dropped"},
      {"wave the right hand", "wave the right hand", ""},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.prompt);
    const PromptReading r = bridge.read(c.prompt);
    EXPECT_EQ(r.text, c.reading);
    if (*c.notice == 0) {
      EXPECT_TRUE(r.notices.empty());
    } else {
      ASSERT_FALSE(r.notices.empty());
      EXPECT_EQ(r.notices[0].rfind(c.notice, 0), 0u) << r.notices[0];
    }
  }
}

TEST(WordBridge, PromptsNamingNothingTheModelCanDoAreRefusedWithTheShortList) {
  REQUIRE_SHIPPED_WORDS(s);
  const WordBridge bridge(s.vocabulary, s.wordnet);
  for (const char* prompt :
       {"jump", "sit down", "a person walks forward then sits down", "happy", "xyzzy", "the", "leap over"}) {
    SCOPED_TRACE(prompt);
    try {
      bridge.read(prompt);
      ADD_FAILURE() << "not refused";
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      EXPECT_EQ(m.rfind("prompt '" + std::string(prompt) + "': ", 0), 0u) << m;
      EXPECT_NE(m.find("actions: bow, call, dance, dash"), std::string::npos) << m;
      EXPECT_NE(m.find("styles: active, angry"), std::string::npos) << m;
      EXPECT_EQ(m.find("masculinity"), std::string::npos) << "lists every word: " << m;
    }
  }
}

TEST(WordBridge, SortsTheVocabularyIntoActionsAndStyles) {
  REQUIRE_SHIPPED_WORDS(s);
  const WordBridge bridge(s.vocabulary, s.wordnet);
  const ModelWords& w = bridge.model_words();
  auto has = [](const std::vector<std::string>& v, const char* x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  for (const char* a : {"walk", "run", "dash", "wave", "kick", "punch", "bow", "dance", "raise", "turn", "slash"})
    EXPECT_TRUE(has(w.actions, a)) << a;
  for (const char* a : {"hand", "tire", "exhaust", "show", "walks", "left"}) EXPECT_FALSE(has(w.actions, a)) << a;
  for (const char* st : {"happy", "elderly", "tired", "angry", "youthful"}) EXPECT_TRUE(has(w.styles, st)) << st;
  for (const char* o : {"hand", "person", "sword", "the"}) EXPECT_TRUE(has(w.other, o)) << o;
}

TEST(WordBridge, KnownWordsAreNeverRewritten) {
  REQUIRE_SHIPPED_WORDS(s);
  const WordBridge bridge(s.vocabulary, s.wordnet);
  const PromptReading r = bridge.read("An elderly person waves the left hand, sadly");
  EXPECT_EQ(r.text, "An elderly person waves the left hand, sadly");
  EXPECT_TRUE(r.notices.empty());
}

}  // namespace
}  // namespace pcmdm
