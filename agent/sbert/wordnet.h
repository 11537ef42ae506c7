// WordNet (Debian wordnet-base, /usr/share/wordnet/data.{noun,verb,adj,adv})
// as a general-English corpus for pre-training the base sentence encoder:
// every synset with its lemmas, gloss (definition; examples dropped) and its
// hypernym, holonym and meronym links, and the text pairs a contrastive loss
// trains on.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace zsn::agent::sbert {

struct Synset {
  std::string id;                      // "n02818832"
  std::vector<std::string> lemmas;     // "bed", "water bed" (underscores as spaces)
  std::string gloss;                   // the definition, without the quoted examples
  std::vector<std::string> hypernyms;  // synset ids (@, @i)
  std::vector<std::string> related;    // holonyms and meronyms (#m #s #p %m %s %p)
};

// The folder with data.noun etc.: $ZSN_WORDNET, else /usr/share/wordnet.
std::string DefaultWordNetDir();
// Reads the four data files (errors name the file and line); synsets in file order.
std::vector<Synset> ReadWordNet(const std::string& dir);

struct TextPair {
  std::string anchor, positive;
};

// The training pairs, in a fixed order: (lemma, its definition) for every
// lemma of a synset, (lemma, another lemma of it), (lemma, a lemma of each
// hypernym), (lemma, a lemma of each holonym/meronym).
std::vector<TextPair> WordNetPairs(const std::vector<Synset>& synsets);

}  // namespace zsn::agent::sbert
