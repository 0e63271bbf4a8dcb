#include "data/bandai_text.h"

#include <algorithm>
#include <cstring>

namespace pcmdm {

namespace {

struct Action {
  const char* label;
  const char* imperative;    // "wave the left hand"
  const char* third_person;  // "waves the left hand"
};

// Content labels of Bandai ds1 and ds2 (cfg/content_label.txt without the "dataset-N_" prefix).
const Action kActions[] = {
    {"walk", "walk forward", "walks forward"},
    {"run", "run forward", "runs forward"},
    {"dash", "dash forward", "dashes forward"},
    {"walk-back", "walk backward", "walks backward"},
    {"walk-left", "walk to the left", "walks to the left"},
    {"walk-right", "walk to the right", "walks to the right"},
    {"walk-turn-left", "walk and turn left", "walks and turns left"},
    {"walk-turn-right", "walk and turn right", "walks and turns right"},
    {"bow", "bow", "bows"},
    {"bye", "wave goodbye with one hand", "waves goodbye with one hand"},
    {"byebye", "wave goodbye with both hands", "waves goodbye with both hands"},
    {"guide", "gesture to show the way", "gestures to show the way"},
    {"respond", "respond to a call", "responds to a call"},
    {"call", "call someone over", "calls someone over"},
    {"punch", "throw a punch", "throws a punch"},
    {"kick", "kick", "kicks"},
    {"slash", "slash with a sword", "slashes with a sword"},
    {"dance-long", "dance", "dances"},
    {"dance-short", "dance briefly", "dances briefly"},
    {"wave-both-hands", "wave both hands", "waves both hands"},
    {"wave-left-hand", "wave the left hand", "waves the left hand"},
    {"wave-right-hand", "wave the right hand", "waves the right hand"},
    {"raise-up-both-hands", "raise both hands", "raises both hands"},
    {"raise-up-left-hand", "raise the left hand", "raises the left hand"},
    {"raise-up-right-hand", "raise the right hand", "raises the right hand"},
};

struct Style {
  const char* label;
  const char* tag;     // "walk forward, <tag>"; empty for the neutral style
  const char* person;  // "<person> walks forward"
  const char* manner;  // "walk forward <manner>"
};

// Style labels of ds1 and ds2 ("chimpira" is Japanese for a street thug).
const Style kStyles[] = {
    {"normal", "", "a person", "normally"},
    {"happy", "happy", "a happy person", "happily"},
    {"sad", "sad", "a sad person", "sadly"},
    {"angry", "angry", "an angry person", "angrily"},
    {"proud", "proud", "a proud person", "proudly"},
    {"not-confident", "not confident", "an unconfident person", "without confidence"},
    {"masculinity", "masculine", "a masculine person", "in a masculine way"},
    {"masculine", "masculine", "a masculine person", "in a masculine way"},
    {"feminine", "feminine", "a feminine person", "in a feminine way"},
    {"childish", "childish", "a child", "like a child"},
    {"old", "old", "an old person", "like an old person"},
    {"elderly", "elderly", "an elderly person", "like an elderly person"},
    {"tired", "tired", "a tired person", "wearily"},
    {"exhausted", "exhausted", "an exhausted person", "in an exhausted way"},
    {"active", "active", "an energetic person", "energetically"},
    {"youthful", "youthful", "a young person", "in a youthful way"},
    {"musical", "theatrical", "a musical performer", "like in a musical"},
    {"giant", "giant", "a giant", "like a giant"},
    {"chimpira", "thuggish", "a thug", "like a thug"},
};

std::string words_of(const std::string& label) {
  std::string w = label;
  std::replace(w.begin(), w.end(), '-', ' ');
  std::replace(w.begin(), w.end(), '_', ' ');
  return w;
}

// "wave left hand" -> "waves left hand"
std::string conjugate(const std::string& phrase) {
  const size_t sp = phrase.find(' ');
  std::string verb = phrase.substr(0, sp), rest = sp == std::string::npos ? "" : phrase.substr(sp);
  auto ends = [&](const char* s) {
    const size_t n = std::strlen(s);
    return verb.size() >= n && verb.compare(verb.size() - n, n, s) == 0;
  };
  if (ends("s") || ends("sh") || ends("ch") || ends("x") || ends("z") || ends("o"))
    verb += "es";
  else if (verb.size() > 1 && ends("y") && !std::strchr("aeiou", verb[verb.size() - 2]))
    verb = verb.substr(0, verb.size() - 1) + "ies";
  else
    verb += "s";
  return verb + rest;
}

std::string article_for(const std::string& word) {
  return !word.empty() && std::strchr("aeiou", word[0]) ? "an " : "a ";
}

}  // namespace

std::string strip_bandai_prefix(const std::string& label) {
  if (label.rfind("dataset-", 0) == 0) {
    const size_t us = label.find('_');
    if (us != std::string::npos) return label.substr(us + 1);
  }
  return label;
}

std::vector<std::string> bandai_texts(const std::string& content_label, const std::string& style_label) {
  const std::string content = strip_bandai_prefix(content_label), style = strip_bandai_prefix(style_label);
  const std::string content_words = words_of(content), style_words = words_of(style);
  std::string imperative = content_words, third = conjugate(content_words);
  for (const Action& a : kActions)
    if (content == a.label) imperative = a.imperative, third = a.third_person;
  std::string tag = style_words, person = article_for(style_words) + style_words + " person",
              manner = "in " + article_for(style_words) + style_words + " way";
  for (const Style& s : kStyles)
    if (style == s.label) tag = s.tag, person = s.person, manner = s.manner;

  std::vector<std::string> texts;
  auto add = [&](const std::string& t) {
    if (!t.empty() && std::find(texts.begin(), texts.end(), t) == texts.end()) texts.push_back(t);
  };
  add(tag.empty() ? imperative : imperative + ", " + tag);
  add(person + " " + third);
  add(imperative + " " + manner);
  add(imperative);
  add(style_words.empty() ? content_words : content_words + ", " + style_words);
  return texts;
}

std::string action_of(const std::string& text) {
  std::string a = text.substr(0, text.find(','));
  while (!a.empty() && a.back() == ' ') a.pop_back();
  return a;
}

}  // namespace pcmdm
