#include "agent/sbert/train.h"

#include <gtest/gtest.h>

#include "tests/agent/sbert/one_thread.h"

#include <cstdio>

#include "agent/sbert/classifier.h"
#include "core/error.h"

namespace zsn::agent::sbert {
namespace {

using api::RoomType;

BertConfig Tiny() {
  BertConfig c;
  c.hidden_size = 16;
  c.num_hidden_layers = 1;
  c.num_attention_heads = 2;
  c.intermediate_size = 32;
  c.max_position_embeddings = 16;
  c.hidden_dropout_prob = 0.0;
  c.attention_probs_dropout_prob = 0.0;
  return c;
}

std::vector<TextPair> Pairs() {
  const char* words[] = {"bed", "sofa", "sink", "stove", "toilet", "desk", "shower", "fridge",
                         "lamp", "chair", "oven", "bathtub", "pillow", "mirror", "towel", "table"};
  const char* glosses[] = {"sleep at night", "sit in the lounge", "wash hands", "cook food", "flush waste", "write work",
                           "wash body water", "cold food storage", "light at night", "sit at a table", "bake food",
                           "bathe in water", "rest the head", "see a reflection", "dry the body", "eat a meal"};
  std::vector<TextPair> p;
  for (int i = 0; i < 16; ++i) p.push_back({words[i], glosses[i]});
  return p;
}

double LossOf(const std::string& line) {
  double loss = 0.0;
  const size_t at = line.find("loss ");
  if (at != std::string::npos) std::sscanf(line.c_str() + at, "loss %lf", &loss);
  return loss;
}

TEST(Train, PretrainingLowersTheLossAndIsSeeded) {
  PretrainOptions o;
  o.config = Tiny();
  o.vocab.size = 200;
  o.vocab.min_count = 1;
  o.steps = 60;
  o.batch = 8;
  o.lr = 5e-3;
  o.log_every = 10;
  std::vector<std::string> lines;
  const auto a = Pretrain(Pairs(), {}, o, [&](const std::string& l) { lines.push_back(l); });
  ASSERT_GE(lines.size(), 7u);  // the vocabulary line and six loss lines
  EXPECT_LT(LossOf(lines.back()), 0.7 * LossOf(lines[1])) << lines[1] << " / " << lines.back();
  const auto b = Pretrain(Pairs(), {}, o, [](const std::string&) {});
  EXPECT_EQ(a->Embed("a bed"), b->Embed("a bed"));  // the same seed, the same weights
  o.batch = 100;
  EXPECT_THROW(Pretrain(Pairs(), {}, o, [](const std::string&) {}), Error);
}

TEST(Train, TripletsFollowTheFiltersAndFinetuningKeepsTheBest) {
  const auto base = SentenceEncoder::Create(Tiny(), Tokenizer({"[PAD]", "[UNK]", "[CLS]", "[SEP]", "bed", "sink",
                                                               "toilet", "stove", "pillow", "oven", ","}),
                                            5);
  const std::vector<RoomSample> train = {{RoomType::kBedroom, "bedroom", {"bed", "pillow"}},
                                         {RoomType::kBathroom, "bathroom", {"sink", "toilet"}},
                                         {RoomType::kKitchen, "kitchen", {"stove", "oven", "sink"}}};
  FinetuneOptions all;
  all.positive_min = 0.0;  // every room a positive
  all.negative_max = 1.0;  // every other room a negative
  TripletStats st;
  const auto triplets = MakeTriplets(*base, train, all, &st);
  EXPECT_EQ(st.rooms, 3);
  EXPECT_EQ(st.kept, 3);
  ASSERT_EQ(triplets.size(), 3u);
  for (const Triplet& t : triplets) {
    EXPECT_EQ(t.anchor, std::string(api::RoomTypeText(t.room)));
    EXPECT_NE(t.positive, t.negative);
    EXPECT_FALSE(t.positive.empty());
  }
  FinetuneOptions none = all;
  none.positive_min = 1.01;  // no description can pass
  TripletStats st2;
  EXPECT_TRUE(MakeTriplets(*base, train, none, &st2).empty());
  EXPECT_EQ(st2.not_positive, 3);

  FinetuneOptions f = all;
  f.epochs = 6;
  f.lr = 1e-2;
  f.patience = 3;
  std::vector<std::string> lines;
  const auto tuned = Finetune(*base, triplets, train, f, [&](const std::string& l) { lines.push_back(l); });
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines[0].find("validation top-1 before"), std::string::npos);
  std::shared_ptr<const SentenceEncoder> b(base.get(), [](const SentenceEncoder*) {});
  std::shared_ptr<const SentenceEncoder> t(tuned.get(), [](const SentenceEncoder*) {});
  EXPECT_GE(Evaluate(EmbeddingClassifier(t), train).top1, Evaluate(EmbeddingClassifier(b), train).top1);
  EXPECT_THROW(Finetune(*base, {}, train, f, [](const std::string&) {}), Error);
}

}  // namespace
}  // namespace zsn::agent::sbert
