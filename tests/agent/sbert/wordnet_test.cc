#include "agent/sbert/wordnet.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "agent/sbert/tokenizer.h"
#include "agent/sbert/vocab.h"
#include "core/error.h"

namespace zsn::agent::sbert {
namespace {

namespace fs = std::filesystem;

TEST(WordNet, ParsesSynsetsAndMakesPairs) {
  const fs::path dir = fs::temp_directory_path() / "zsn_wordnet_test";
  fs::create_directories(dir);
  {
    std::ofstream n(dir / "data.noun");
    n << "  1 This software and database is being provided\n"
      << "02818832 06 n 02 bed 0 sack 0 002 @ 02821943 n 0000 #p 02821627 n 0000 | a piece of furniture that "
         "provides a place to sleep; \"he sat on the edge of the bed\"\n"
      << "02821943 06 n 01 bedroom_furniture 0 000 | furniture intended for use in a bedroom\n"
      << "02821627 06 n 01 bedroom 0 000 | a room used primarily for sleeping\n";
    for (const char* f : {"data.verb", "data.adj", "data.adv"}) std::ofstream(dir / f) << "";
  }
  const auto synsets = ReadWordNet(dir.string());
  ASSERT_EQ(synsets.size(), 3u);
  EXPECT_EQ(synsets[0].id, "n02818832");
  EXPECT_EQ(synsets[0].lemmas, (std::vector<std::string>{"bed", "sack"}));
  EXPECT_EQ(synsets[0].gloss, "a piece of furniture that provides a place to sleep");  // examples dropped
  EXPECT_EQ(synsets[0].hypernyms, (std::vector<std::string>{"n02821943"}));
  EXPECT_EQ(synsets[1].lemmas, (std::vector<std::string>{"bedroom furniture"}));
  const auto pairs = WordNetPairs(synsets);
  auto has = [&](const std::string& a, const std::string& p) {
    return std::any_of(pairs.begin(), pairs.end(), [&](const TextPair& t) { return t.anchor == a && t.positive == p; });
  };
  EXPECT_TRUE(has("bed", "a piece of furniture that provides a place to sleep"));
  EXPECT_TRUE(has("sack", "bed"));                // synonyms
  EXPECT_TRUE(has("bed", "bedroom furniture"));   // hypernym
  EXPECT_TRUE(has("bed", "bedroom"));             // holonym
  EXPECT_TRUE(has("bedroom", "a room used primarily for sleeping"));
  fs::remove(dir / "data.adv");
  EXPECT_THROW(ReadWordNet(dir.string()), IoError);
  fs::remove_all(dir);
}

TEST(WordNet, TheInstalledDatabase) {
  if (!fs::exists(fs::path(DefaultWordNetDir()) / "data.noun")) GTEST_SKIP() << "wordnet-base is not installed";
  const auto synsets = ReadWordNet(DefaultWordNetDir());
  EXPECT_GT(synsets.size(), 100000u);  // WordNet 3.0: 117,659 synsets
  const auto bed = std::find_if(synsets.begin(), synsets.end(), [](const Synset& s) { return s.id == "n02818832"; });
  ASSERT_NE(bed, synsets.end());
  EXPECT_EQ(bed->lemmas.front(), "bed");
  EXPECT_EQ(bed->gloss, "a piece of furniture that provides a place to sleep");
}

TEST(Vocab, FrequentWordsWholeRareWordsInPieces) {
  std::vector<std::string> texts;
  for (int i = 0; i < 5; ++i) texts.push_back("the kitchen has a sink and a stove");
  texts.push_back("a dishwasher");
  VocabOptions o;
  o.size = 60;
  o.min_count = 2;
  const auto vocab = BuildWordPieceVocab(texts, o);
  EXPECT_EQ(vocab, BuildWordPieceVocab(texts, o));  // deterministic
  EXPECT_LE(vocab.size(), 60u);
  EXPECT_EQ(std::vector<std::string>(vocab.begin(), vocab.begin() + 5),
            (std::vector<std::string>{"[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]"}));
  const Tokenizer t(vocab);
  EXPECT_TRUE(t.Has("kitchen"));
  EXPECT_FALSE(t.Has("dishwasher"));  // seen once
  // Every word splits into pieces, none unknown.
  for (const std::string& p : t.WordPieces("dishwasher stove")) EXPECT_NE(p, "[UNK]");
  EXPECT_EQ(t.WordPieces("stove"), (std::vector<std::string>{"stove"}));
}

}  // namespace
}  // namespace zsn::agent::sbert
