#include "text/function_words.h"

#include <set>

namespace pcmdm {

bool is_function_word(const std::string& word) {
  static const std::set<std::string> kWords = {
      // articles, determiners, numbers
      "a", "an", "the", "this", "that", "these", "those", "some", "any", "each", "every", "all", "both", "either",
      "neither", "another", "other", "one", "two", "three", "few", "several", "many", "much", "more", "most", "no",
      "such",
      // pronouns
      "i", "me", "my", "mine", "you", "your", "yours", "he", "him", "his", "she", "her", "hers", "it", "its", "we",
      "us", "our", "ours", "they", "them", "their", "theirs", "himself", "herself", "itself", "themselves", "myself",
      "yourself", "oneself", "who", "whom", "whose", "which", "what",
      // prepositions and particles
      "about", "above", "across", "after", "against", "along", "among", "around", "at", "before", "behind", "below",
      "beneath", "beside", "between", "beyond", "by", "down", "during", "for", "from", "in", "inside", "into", "like",
      "near", "of", "off", "on", "onto", "out", "outside", "over", "past", "through", "throughout", "to", "toward",
      "towards", "under", "until", "till", "up", "upon", "via", "with", "within", "without", "away",
      // conjunctions and sequence words
      "and", "or", "but", "nor", "so", "yet", "then", "than", "while", "whilst", "when", "whenever", "as", "because",
      "if", "though", "although", "once", "twice", "again", "also", "too", "next", "first", "finally", "afterwards",
      "afterward", "later", "now", "still", "just", "very", "really", "quite", "here", "there", "not", "please",
      "times", "time",
      // auxiliaries and light verbs
      "am", "is", "are", "was", "were", "be", "been", "being", "do", "does", "did", "doing", "done", "has", "have",
      "had", "having", "will", "would", "shall", "should", "can", "could", "may", "might", "must", "let", "lets", "s",
      "t", "begin", "begins", "began", "start", "starts", "started", "continue", "continues", "keep", "keeps", "go",
      "goes", "going", "went", "gone", "take", "takes", "taking", "took", "make", "makes", "making", "made", "get",
      "gets", "getting", "got"};
  if (!word.empty() && word.find_first_not_of("0123456789") == std::string::npos) return true;
  return kWords.count(word) != 0;
}

bool is_direction_word(const std::string& word) {
  static const std::set<std::string> kWords = {
      "left", "right", "forward", "forwards", "backward", "backwards", "back",      "ahead",           "up",
      "down", "over",  "around",  "sideways", "both",     "one",       "clockwise", "counterclockwise"};
  return kWords.count(word) != 0;
}

}  // namespace pcmdm
