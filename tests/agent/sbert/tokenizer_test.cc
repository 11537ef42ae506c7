#include "agent/sbert/tokenizer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace zsn::agent::sbert {
namespace {

using Tokens = std::vector<std::string>;

Tokenizer Small() {
  return Tokenizer({"[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]", "un", "##aff", "##able", "runn", "##ing", "want",
                    "##ed", "wa", ",", "!", "the", "cafe", "hello", "world", "bed", "##room", "chair"});
}

TEST(Tokenizer, BasicTokensLowerCaseStripAccentsAndSplitPunctuation) {
  const Tokenizer t = Small();
  EXPECT_EQ(t.BasicTokens("  Héllo,\tWORLD!  "), (Tokens{"hello", ",", "world", "!"}));
  EXPECT_EQ(t.BasicTokens("Café Ñandú ŁÓDŹ"), (Tokens{"cafe", "nandu", "łodz"}));
  EXPECT_EQ(t.BasicTokens("a\x01" "b c"), (Tokens{"ab", "c"}));  // control characters dropped
  EXPECT_EQ(t.BasicTokens("chest-of-drawers"), (Tokens{"chest", "-", "of", "-", "drawers"}));
  EXPECT_EQ(t.BasicTokens("床和椅子"), (Tokens{"床", "和", "椅", "子"}));  // CJK one each
  EXPECT_TRUE(t.BasicTokens("").empty());
  EXPECT_TRUE(t.BasicTokens(" \n\t ").empty());
}

TEST(Tokenizer, WordPieceGreedyLongestMatchFirst) {
  const Tokenizer t = Small();
  // The examples of Hugging Face's tests and the BERT paper.
  // "##want" is not in this vocabulary, so "unwanted" cannot be split: [UNK].
  EXPECT_EQ(t.WordPieces("unwanted running"), (Tokens{"[UNK]", "runn", "##ing"}));
  EXPECT_EQ(t.WordPieces("unaffable"), (Tokens{"un", "##aff", "##able"}));
  EXPECT_EQ(t.WordPieces("running, bedroom!"), (Tokens{"runn", "##ing", ",", "bed", "##room", "!"}));
  EXPECT_EQ(t.WordPieces("wanted"), (Tokens{"want", "##ed"}));  // longest first: "want", not "wa"
  EXPECT_EQ(t.WordPieces("unwantedx"), (Tokens{"[UNK]"}));       // a word that cannot be split whole
  EXPECT_EQ(t.WordPieces("sofa chair"), (Tokens{"[UNK]", "chair"}));
  EXPECT_EQ(t.WordPieces(std::string(101, 'a')), (Tokens{"[UNK]"}));  // over 100 characters
}

TEST(Tokenizer, EncodeAddsClsSepAndTruncates) {
  const Tokenizer t = Small();
  const Encoding e = t.Encode("Hello world bedroom");
  EXPECT_EQ(e.tokens, (Tokens{"[CLS]", "hello", "world", "bed", "##room", "[SEP]"}));
  EXPECT_EQ(e.ids, (std::vector<int64_t>{2, 17, 18, 19, 20, 3}));
  const Encoding cut = t.Encode("Hello world bedroom", 4);
  EXPECT_EQ(cut.tokens, (Tokens{"[CLS]", "hello", "world", "[SEP]"}));
  EXPECT_EQ(t.Encode("").ids, (std::vector<int64_t>{2, 3}));
  EXPECT_THROW(t.Encode("x", 1), Error);
  EXPECT_EQ(t.Id("nothing-like-it"), t.unk_id());
}

TEST(Tokenizer, VocabFileErrors) {
  const std::string path = (std::filesystem::temp_directory_path() / "zsn_vocab_test.txt").string();
  {
    std::ofstream out(path);
    out << "[PAD]\n[UNK]\n[CLS]\nhello\n";
  }
  try {
    Tokenizer::FromVocabFile(path);
    ADD_FAILURE() << "no [SEP] accepted";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("[SEP]"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  {
    std::ofstream out(path);
    out << "[PAD]\r\n[UNK]\r\n[CLS]\r\n[SEP]\r\nhello\r\n";  // Windows line ends
  }
  EXPECT_EQ(Tokenizer::FromVocabFile(path).Id("hello"), 4);
  std::filesystem::remove(path);
  EXPECT_THROW(Tokenizer::FromVocabFile(path), IoError);
}

}  // namespace
}  // namespace zsn::agent::sbert
