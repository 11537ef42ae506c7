#include "agent/sbert/wordnet.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "core/error.h"

namespace zsn::agent::sbert {
namespace {

std::string Words(std::string w) {
  for (char& c : w) {
    if (c == '_') c = ' ';
  }
  // Adjective markers such as "(a)" or "(p)".
  const size_t paren = w.find('(');
  if (paren != std::string::npos) w.erase(paren);
  return w;
}

// The definition part of a gloss: up to the first quoted example.
std::string Definition(const std::string& gloss) {
  std::string g = gloss;
  const size_t quote = g.find('"');
  if (quote != std::string::npos) g.erase(quote);
  while (!g.empty() && (g.back() == ' ' || g.back() == ';')) g.pop_back();
  while (!g.empty() && g.front() == ' ') g.erase(0, 1);
  return g;
}

}  // namespace

std::string DefaultWordNetDir() {
  const char* env = std::getenv("ZSN_WORDNET");
  return env && *env ? env : "/usr/share/wordnet";
}

std::vector<Synset> ReadWordNet(const std::string& dir) {
  std::vector<Synset> out;
  // File and the letter its synset ids start with (WordNet's pos letters).
  const std::pair<const char*, char> files[] = {{"noun", 'n'}, {"verb", 'v'}, {"adj", 'a'}, {"adv", 'r'}};
  for (const auto& [pos, letter] : files) {
    const std::string path = (std::filesystem::path(dir) / (std::string("data.") + pos)).string();
    std::ifstream in(path);
    if (!in) throw IoError(path + ": cannot read WordNet (install wordnet-base, or set ZSN_WORDNET)");
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (line.empty() || line[0] == ' ') continue;  // the licence header
      const size_t bar = line.find(" | ");
      std::istringstream f(line.substr(0, bar));
      std::string offset, lex, type, count_hex;
      if (!(f >> offset >> lex >> type >> count_hex)) throw FormatError(path + ":" + std::to_string(number) + ": bad synset line");
      Synset s;
      s.id = letter + offset;
      const int words = std::stoi(count_hex, nullptr, 16);
      for (int i = 0; i < words; ++i) {
        std::string w, lex_id;
        if (!(f >> w >> lex_id)) throw FormatError(path + ":" + std::to_string(number) + ": bad word list");
        s.lemmas.push_back(Words(w));
      }
      int pointers = 0;
      f >> pointers;
      for (int i = 0; i < pointers; ++i) {
        std::string symbol, target, target_pos, source_target;
        if (!(f >> symbol >> target >> target_pos >> source_target)) {
          throw FormatError(path + ":" + std::to_string(number) + ": bad pointer list");
        }
        const std::string id = (target_pos == "s" ? 'a' : target_pos[0]) + target;  // satellites are adjectives
        if (symbol == "@" || symbol == "@i") s.hypernyms.push_back(id);
        if (symbol == "#m" || symbol == "#s" || symbol == "#p" || symbol == "%m" || symbol == "%s" || symbol == "%p") {
          s.related.push_back(id);
        }
      }
      if (bar != std::string::npos) s.gloss = Definition(line.substr(bar + 3));
      out.push_back(std::move(s));
    }
  }
  if (out.empty()) throw FormatError(dir + ": no WordNet synsets read");
  return out;
}

std::vector<TextPair> WordNetPairs(const std::vector<Synset>& synsets) {
  std::unordered_map<std::string, const Synset*> by_id;
  for (const Synset& s : synsets) by_id.emplace(s.id, &s);
  std::vector<TextPair> pairs;
  for (const Synset& s : synsets) {
    for (size_t i = 0; i < s.lemmas.size(); ++i) {
      const std::string& a = s.lemmas[i];
      if (!s.gloss.empty()) pairs.push_back({a, s.gloss});
      for (size_t j = 0; j < s.lemmas.size(); ++j) {
        if (j != i) pairs.push_back({a, s.lemmas[j]});
      }
      if (i > 0) continue;  // the links once per synset, from its first lemma
      for (const std::vector<std::string>* links : {&s.hypernyms, &s.related}) {
        for (const std::string& id : *links) {
          auto it = by_id.find(id);
          if (it != by_id.end() && !it->second->lemmas.empty()) pairs.push_back({a, it->second->lemmas.front()});
        }
      }
    }
  }
  return pairs;
}

}  // namespace zsn::agent::sbert
