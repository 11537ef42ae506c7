#include "agent/sbert/vocab.h"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

#include "agent/sbert/tokenizer.h"

namespace zsn::agent::sbert {
namespace {

// Code point boundaries of a UTF-8 word.
std::vector<size_t> Starts(const std::string& w) {
  std::vector<size_t> s;
  for (size_t i = 0; i < w.size();) {
    s.push_back(i);
    const auto b = static_cast<unsigned char>(w[i]);
    i += b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 1;
  }
  s.push_back(w.size());
  return s;
}

std::vector<std::pair<std::string, long>> ByCount(const std::unordered_map<std::string, long>& counts) {
  std::vector<std::pair<std::string, long>> v(counts.begin(), counts.end());
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second > b.second || (a.second == b.second && a.first < b.first); });
  return v;
}

}  // namespace

std::vector<std::string> BuildWordPieceVocab(const std::vector<std::string>& texts, const VocabOptions& options) {
  const Tokenizer basic({"[PAD]", "[UNK]", "[CLS]", "[SEP]"});
  std::unordered_map<std::string, long> words;
  for (const std::string& t : texts) {
    for (std::string& w : basic.BasicTokens(t)) ++words[w];
  }
  std::vector<std::string> vocab = {"[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]"};
  std::set<std::string> have(vocab.begin(), vocab.end());
  auto add = [&](const std::string& t) {
    if (static_cast<int>(vocab.size()) < options.size && have.insert(t).second) vocab.push_back(t);
  };
  // Characters: alone and as continuations.
  std::map<std::string, long> chars;
  for (const auto& [w, n] : words) {
    const auto s = Starts(w);
    for (size_t i = 0; i + 1 < s.size(); ++i) chars[w.substr(s[i], s[i + 1] - s[i])] += n;
  }
  for (const auto& [c, n] : chars) add(c);
  for (const auto& [c, n] : chars) add("##" + c);
  // Whole words.
  const int room = options.size - static_cast<int>(vocab.size());
  const int word_budget = static_cast<int>(room * options.words_share);
  int added = 0;
  std::unordered_map<std::string, long> left;
  for (const auto& [w, n] : ByCount(words)) {
    if (n >= options.min_count && added < word_budget && Starts(w).size() > 2) {
      add(w);
      ++added;
    } else if (!have.count(w)) {
      left[w] = n;
    }
  }
  // Pieces of the words left out.
  std::unordered_map<std::string, long> pieces;
  for (const auto& [w, n] : left) {
    const auto s = Starts(w);
    const size_t len = s.size() - 1;
    for (size_t k = 2; k <= 6 && k < len; ++k) {
      pieces[w.substr(0, s[k])] += n;                    // word-initial
      pieces["##" + w.substr(s[len - k])] += n;          // ending
    }
  }
  for (const auto& [p, n] : ByCount(pieces)) {
    if (static_cast<int>(vocab.size()) >= options.size) break;
    add(p);
  }
  return vocab;
}

}  // namespace zsn::agent::sbert
