// BERT-uncased text handling, as Hugging Face's BertTokenizer does it: a basic
// tokenizer (clean control characters, lower-case, strip accents, split on
// whitespace and punctuation, CJK characters one token each) and WordPiece
// over a vocab.txt (greedy longest match first, continuation pieces prefixed
// "##", a word that cannot be split becomes [UNK]). Encode adds [CLS] and
// [SEP] and truncates to a maximum length.
//
// Accent stripping covers Latin letters of U+00C0-U+017F (the NFD
// decomposition of those, without a Unicode library); other characters pass
// through unchanged.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace zsn::agent::sbert {

struct Encoding {
  std::vector<int64_t> ids;  // [CLS] pieces... [SEP]
  std::vector<std::string> tokens;
};

class Tokenizer {
 public:
  // One token per line; [PAD], [UNK], [CLS], [SEP] must be in it. Errors name the file.
  static Tokenizer FromVocabFile(const std::string& path);
  explicit Tokenizer(std::vector<std::string> vocab, bool lower_case = true);

  std::vector<std::string> BasicTokens(std::string_view text) const;
  std::vector<std::string> WordPieces(std::string_view text) const;
  // At most max_length ids including [CLS] and [SEP] (max_length >= 2).
  Encoding Encode(std::string_view text, int max_length = 128) const;

  int64_t Id(const std::string& token) const;  // the [UNK] id when absent
  bool Has(const std::string& token) const { return ids_.count(token) > 0; }
  const std::vector<std::string>& vocab() const { return vocab_; }
  int64_t pad_id() const { return pad_; }
  int64_t unk_id() const { return unk_; }
  int64_t cls_id() const { return cls_; }
  int64_t sep_id() const { return sep_; }

 private:
  std::vector<std::string> vocab_;
  std::unordered_map<std::string, int64_t> ids_;
  bool lower_case_ = true;
  int64_t pad_ = 0, unk_ = 0, cls_ = 0, sep_ = 0;
};

}  // namespace zsn::agent::sbert
