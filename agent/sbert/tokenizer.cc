#include "agent/sbert/tokenizer.h"

#include <fstream>
#include <utility>

#include "core/error.h"

namespace zsn::agent::sbert {
namespace {

// Decodes one UTF-8 code point at s[i], advancing i; invalid bytes become U+FFFD.
char32_t Next(std::string_view s, size_t& i) {
  const auto b = static_cast<unsigned char>(s[i]);
  int len = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
  if (len == 0 || i + len > s.size()) {
    ++i;
    return 0xFFFD;
  }
  char32_t c = len == 1 ? b : len == 2 ? (b & 0x1F) : len == 3 ? (b & 0x0F) : (b & 0x07);
  for (int k = 1; k < len; ++k) {
    const auto cb = static_cast<unsigned char>(s[i + k]);
    if ((cb >> 6) != 0x2) {
      ++i;
      return 0xFFFD;
    }
    c = (c << 6) | (cb & 0x3F);
  }
  i += len;
  return c;
}

void Append(std::string& out, char32_t c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

bool IsWhitespace(char32_t c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == 0xA0 || c == 0x1680 || (c >= 0x2000 && c <= 0x200A) ||
         c == 0x2028 || c == 0x2029 || c == 0x202F || c == 0x205F || c == 0x3000;
}

bool IsControl(char32_t c) {
  if (c == '\t' || c == '\n' || c == '\r') return false;
  return c < 0x20 || (c >= 0x7F && c < 0xA0) || c == 0xFFFD || (c >= 0x200B && c <= 0x200F);
}

bool IsPunctuation(char32_t c) {
  // BERT treats every non-letter/number ASCII character as punctuation, and
  // the Unicode punctuation blocks.
  if ((c >= 33 && c <= 47) || (c >= 58 && c <= 64) || (c >= 91 && c <= 96) || (c >= 123 && c <= 126)) return true;
  return (c >= 0x2010 && c <= 0x2027) || (c >= 0x2030 && c <= 0x205E) || (c >= 0x3001 && c <= 0x3003) ||
         (c >= 0x300C && c <= 0x3011) || c == 0xA1 || c == 0xA7 || c == 0xAB || c == 0xB6 || c == 0xB7 || c == 0xBB ||
         c == 0xBF;
}

bool IsCjk(char32_t c) {
  return (c >= 0x4E00 && c <= 0x9FFF) || (c >= 0x3400 && c <= 0x4DBF) || (c >= 0x20000 && c <= 0x2A6DF) ||
         (c >= 0xF900 && c <= 0xFAFF) || (c >= 0x2F800 && c <= 0x2FA1F);
}

// Lower case and accents off, for ASCII, Latin-1 Supplement and Latin
// Extended-A (tables generated from Unicode's NFD: the base letter of each
// code point, or 0 where it has none), Greek and Cyrillic capitals.
char32_t Fold(char32_t c, bool lower) {
  if (c < 0x80) return lower && c >= 'A' && c <= 'Z' ? c + 32 : c;
  if (!lower) return c;
  static const char kLatin1[] =  // U+00C0..U+00FF
      "aaaaaa\0ceeeeiiii\0nooooo\0\0uuuuy\0\0aaaaaa\0ceeeeiiii\0nooooo\0\0uuuuy\0y";
  static const char kExtA[] =  // U+0100..U+017F
      "aaaaaaccccccccdd\0\0eeeeeeeeeegggggggghh\0\0iiiiiiiii\0\0\0jjkk\0llllll\0\0\0\0nnnnnn\0\0\0oooooo\0\0"
      "rrrrrrsssssssstttt\0\0uuuuuuuuuuuuwwyyyzzzzzz\0";
  // Letters without a decomposition: capital -> small.
  static const std::pair<char32_t, char32_t> kPairs[] = {{0xC6, 0xE6},   {0xD0, 0xF0},   {0xD8, 0xF8},
                                                         {0xDE, 0xFE},   {0x110, 0x111}, {0x126, 0x127},
                                                         {0x132, 0x133}, {0x13F, 0x140}, {0x141, 0x142},
                                                         {0x14A, 0x14B}, {0x152, 0x153}, {0x166, 0x167}};
  char base = 0;
  if (c >= 0xC0 && c <= 0xFF) base = kLatin1[c - 0xC0];
  if (c >= 0x100 && c <= 0x17F) base = kExtA[c - 0x100];
  if (base) return static_cast<char32_t>(base);
  for (const auto& [upper, lower_case] : kPairs) {
    if (c == upper) return lower_case;
  }
  if (c >= 0x391 && c <= 0x3A9) return c + 32;  // Greek capitals
  if (c >= 0x410 && c <= 0x42F) return c + 32;  // Cyrillic capitals
  if (c >= 0x300 && c <= 0x36F) return 0;       // combining accents (text already decomposed)
  return c;
}

}  // namespace

Tokenizer Tokenizer::FromVocabFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(path + ": cannot read the vocabulary");
  std::vector<std::string> vocab;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    vocab.push_back(line);
  }
  try {
    return Tokenizer(std::move(vocab));
  } catch (const Error& e) {
    throw FormatError(path + ": " + e.what());
  }
}

Tokenizer::Tokenizer(std::vector<std::string> vocab, bool lower_case) : vocab_(std::move(vocab)), lower_case_(lower_case) {
  for (size_t i = 0; i < vocab_.size(); ++i) ids_.emplace(vocab_[i], static_cast<int64_t>(i));  // first wins
  auto need = [&](const char* t) {
    auto it = ids_.find(t);
    if (it == ids_.end()) throw FormatError(std::string("the vocabulary has no ") + t + " token");
    return it->second;
  };
  pad_ = need("[PAD]");
  unk_ = need("[UNK]");
  cls_ = need("[CLS]");
  sep_ = need("[SEP]");
}

int64_t Tokenizer::Id(const std::string& token) const {
  auto it = ids_.find(token);
  return it == ids_.end() ? unk_ : it->second;
}

std::vector<std::string> Tokenizer::BasicTokens(std::string_view text) const {
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) out.push_back(std::move(cur));
    cur.clear();
  };
  for (size_t i = 0; i < text.size();) {
    const char32_t raw = Next(text, i);
    if (raw == 0 || IsControl(raw)) continue;
    if (IsWhitespace(raw)) {
      flush();
      continue;
    }
    const char32_t c = Fold(raw, lower_case_);
    if (c == 0) continue;  // a combining accent
    if (IsPunctuation(c) || IsCjk(c)) {
      flush();
      std::string one;
      Append(one, c);
      out.push_back(one);
      continue;
    }
    Append(cur, c);
  }
  flush();
  return out;
}

std::vector<std::string> Tokenizer::WordPieces(std::string_view text) const {
  std::vector<std::string> out;
  for (const std::string& word : BasicTokens(text)) {
    // Code point boundaries, so a piece never splits a character.
    std::vector<size_t> starts;
    for (size_t i = 0; i < word.size();) {
      starts.push_back(i);
      Next(word, i);
    }
    if (starts.size() > 100) {
      out.push_back("[UNK]");
      continue;
    }
    starts.push_back(word.size());
    std::vector<std::string> pieces;
    size_t begin = 0;  // index into starts
    bool bad = false;
    while (begin + 1 < starts.size()) {
      size_t end = starts.size() - 1;
      std::string found;
      while (end > begin) {
        std::string piece = word.substr(starts[begin], starts[end] - starts[begin]);
        if (begin > 0) piece = "##" + piece;
        if (ids_.count(piece)) {
          found = std::move(piece);
          break;
        }
        --end;
      }
      if (found.empty()) {
        bad = true;
        break;
      }
      pieces.push_back(std::move(found));
      begin = end;
    }
    if (bad) {
      out.push_back("[UNK]");
    } else {
      out.insert(out.end(), pieces.begin(), pieces.end());
    }
  }
  return out;
}

Encoding Tokenizer::Encode(std::string_view text, int max_length) const {
  if (max_length < 2) throw Error("Tokenizer::Encode: max_length must be at least 2, got " + std::to_string(max_length));
  Encoding e;
  std::vector<std::string> pieces = WordPieces(text);
  if (static_cast<int>(pieces.size()) > max_length - 2) pieces.resize(max_length - 2);
  e.tokens.push_back("[CLS]");
  e.ids.push_back(cls_);
  for (std::string& p : pieces) {
    e.ids.push_back(Id(p));
    e.tokens.push_back(std::move(p));
  }
  e.tokens.push_back("[SEP]");
  e.ids.push_back(sep_);
  return e;
}

}  // namespace zsn::agent::sbert
