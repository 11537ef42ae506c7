// Training the sentence encoder, both stages with MultipleNegativesRankingLoss
// (in-batch negatives, cosine similarities scaled by 20, cross-entropy to the
// matching positive; hard negatives, when given, join the candidates), AdamW,
// linear warm-up over the first 10% of the steps then linear decay, gradient
// norm clipping, every random choice seeded.
//   Pretrain  the base model, from scratch, on WordNet pairs (the role of the
//             paper's base all-MiniLM-L6-v2, which cannot be downloaded here)
//   Finetune  the paper's room fine-tuning: anchor = room name, positive = a
//             room's description, negative = a description the base model
//             does not see as that room; early stopping on validation top-1
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agent/sbert/bert.h"
#include "agent/sbert/rooms.h"
#include "agent/sbert/vocab.h"
#include "agent/sbert/wordnet.h"

namespace zsn::agent::sbert {

using TrainLogger = std::function<void(const std::string& line)>;

struct PretrainOptions {
  BertConfig config;     // vocab_size is set from the vocabulary
  VocabOptions vocab;
  int steps = 4000;
  int batch = 64;
  double lr = 5e-4;
  double clip = 1.0;
  uint64_t seed = 0;
  int log_every = 100;
};

// `extra_texts` join WordNet's text for the vocabulary (object and room names).
std::unique_ptr<SentenceEncoder> Pretrain(const std::vector<TextPair>& pairs, const std::vector<std::string>& extra_texts,
                                          const PretrainOptions& options, const TrainLogger& log);

struct FinetuneOptions {
  int epochs = 50;
  int batch = 16;
  double lr = 2e-5;
  double clip = 0.2;
  int patience = 5;             // epochs without a better validation top-1
  double positive_min = 0.8;    // share of a description's objects the base model assigns to its room
  double negative_max = 0.2;    // at most this share assigned to the anchor's room
  double greedy_max_drop = 1.0; // share of a room's objects the greedy pass may drop (0: no pass)
  uint64_t seed = 0;
};

struct Triplet {
  std::string anchor, positive, negative;
  api::RoomType room = api::RoomType::kOther;
};

struct TripletStats {
  int rooms = 0, kept = 0, dropped_objects = 0, not_positive = 0;
};

// The paper's triplets from train rooms, judged by the base model: each room's
// objects go through the greedy pass (drop the object whose removal most
// raises the base model's probability of the room, while it does), then the
// description is a positive when the base model assigns at least positive_min
// of its objects (each alone) to the room; its negative is a description of
// another room of which at most negative_max of the objects go to this room.
std::vector<Triplet> MakeTriplets(const SentenceEncoder& base, const std::vector<RoomSample>& train,
                                  const FinetuneOptions& options, TripletStats* stats = nullptr);

// Returns the best model on `val` (top-1 of the embedding classifier).
std::unique_ptr<SentenceEncoder> Finetune(const SentenceEncoder& base, const std::vector<Triplet>& triplets,
                                          const std::vector<RoomSample>& val, const FinetuneOptions& options,
                                          const TrainLogger& log);

}  // namespace zsn::agent::sbert
