// A WordPiece vocabulary made from a corpus (for the encoder trained here; a
// downloaded checkpoint brings its own vocab.txt): the special tokens, every
// character seen (alone and as a "##" continuation), the most frequent words,
// then the most frequent word-initial and "##" continuation pieces (2 to 6
// characters) of the words left out, so rare words still split into pieces
// rather than [UNK]. Deterministic: ties break alphabetically.
#pragma once

#include <string>
#include <vector>

namespace zsn::agent::sbert {

struct VocabOptions {
  int size = 8000;      // tokens in all
  int min_count = 2;    // a word needs this many occurrences to be a token
  double words_share = 0.8;  // of the room left after characters, for whole words
};

std::vector<std::string> BuildWordPieceVocab(const std::vector<std::string>& texts, const VocabOptions& options = {});

}  // namespace zsn::agent::sbert
