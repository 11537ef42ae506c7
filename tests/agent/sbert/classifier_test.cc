#include "agent/sbert/classifier.h"

#include <gtest/gtest.h>

#include "tests/agent/sbert/one_thread.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>

#include <unistd.h>

#include "core/error.h"

namespace zsn::agent::sbert {
namespace {

using api::RoomType;

size_t Index(RoomType r) {
  const auto t = api::AllRoomTypes();
  return static_cast<size_t>(std::find(t.begin(), t.end(), r) - t.begin());
}

std::vector<RoomSample> Train() {
  return {{RoomType::kBedroom, "bedroom", {"bed"}},
          {RoomType::kBedroom, "bedroom", {"bed", "lamp", "bed"}},
          {RoomType::kKitchen, "kitchen", {"sink", "lamp"}}};
}

TEST(Rooms, ReadsMapsAndSkipsUnknownLabels) {
  const std::string path = (std::filesystem::temp_directory_path() / "zsn_rooms_test.jsonl").string();
  {
    std::ofstream out(path);
    out << R"({"room": "family room", "objects": ["sofa", "tv"]})" << "\n\n"
        << R"({"room": "spaceship bridge", "objects": ["chair"]})" << "\n"
        << R"({"room": "bathroom", "objects": []})" << "\n";
  }
  const RoomData d = ReadRoomSamples(path);
  ASSERT_EQ(d.samples.size(), 2u);
  EXPECT_EQ(d.samples[0].room, RoomType::kLivingRoom);
  EXPECT_EQ(d.samples[0].label, "family room");
  EXPECT_EQ(d.samples[1].room, RoomType::kBathroom);
  EXPECT_EQ(d.unmapped.at("spaceship bridge"), 1);
  {
    std::ofstream out(path);
    out << R"({"room": "kitchen", "objects": ["sink"]})" << "\n" << R"({"room": "kitchen", "objects": "sink"})" << "\n";
  }
  try {
    ReadRoomSamples(path);
    ADD_FAILURE() << "a malformed line was read";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(ReadRoomSamples(path), IoError);
  EXPECT_EQ(Describe({"lamp", "bed", "lamp", ""}), "bed, lamp");
  EXPECT_EQ(Describe({}), "");
}

TEST(NaiveBayes, HandComputedPosterior) {
  // 15 classes, alpha 1. P(bedroom) = (2+1)/(3+15), P(kitchen) = (1+1)/18, others 1/18.
  // P(bed | bedroom) = (2+1)/(2+2), P(bed | kitchen) = (0+1)/(1+2), P(bed | other) = 1/2.
  const NaiveBayesClassifier nb(Train());
  const std::vector<double> p = nb.Classify({"bed"});
  const double bedroom = 3.0 / 18 * 3.0 / 4, kitchen = 2.0 / 18 * 1.0 / 3, other = 1.0 / 18 * 1.0 / 2;
  const double z = bedroom + kitchen + 13 * other;
  EXPECT_NEAR(p[Index(RoomType::kBedroom)], bedroom / z, 1e-12);
  EXPECT_NEAR(p[Index(RoomType::kKitchen)], kitchen / z, 1e-12);
  EXPECT_NEAR(p[Index(RoomType::kGarage)], other / z, 1e-12);
  EXPECT_NEAR(std::accumulate(p.begin(), p.end(), 0.0), 1.0, 1e-12);
  // Sink points to the kitchen; an object never seen is no evidence (the prior).
  const std::vector<double> s = nb.Classify({"sink"});
  EXPECT_EQ(std::max_element(s.begin(), s.end()) - s.begin(), static_cast<long>(Index(RoomType::kKitchen)));
  const std::vector<double> u = nb.Classify({"spaceship"});
  EXPECT_NEAR(u[Index(RoomType::kBedroom)], 3.0 / 18, 1e-12);
  // No objects: uniform.
  for (double v : nb.Classify({})) EXPECT_NEAR(v, 1.0 / 15, 1e-12);
  EXPECT_THROW(NaiveBayesClassifier(std::vector<RoomSample>{}), Error);
}

TEST(NaiveBayes, SavedCountsLoadBackToTheSameClassifier) {
  const NaiveBayesClassifier nb(Train(), 0.5);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("zsn_nb_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "nb.json").string();
  nb.Save(path);
  const NaiveBayesClassifier back = NaiveBayesClassifier::Load(path);
  for (const std::vector<std::string>& objects :
       std::vector<std::vector<std::string>>{{"bed"}, {"sink", "bed"}, {"spaceship"}, {}}) {
    const std::vector<double> a = nb.Classify(objects), b = back.Classify(objects);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-12);
  }
  // Bad files name the problem.
  std::ofstream(dir / "bad.json") << "{\"alpha\": 1, \"classes\": [\"bedroom\"], \"rooms_per_class\": [1], \"present\": {}}";
  try {
    NaiveBayesClassifier::Load((dir / "bad.json").string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("classes"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "junk.json") << "not json";
  EXPECT_THROW(NaiveBayesClassifier::Load((dir / "junk.json").string()), Error);
  EXPECT_THROW(NaiveBayesClassifier::Load((dir / "missing.json").string()), Error);
  std::filesystem::remove_all(dir);
}

TEST(Majority, FrequenciesAndEvaluation) {
  const MajorityClassifier m(Train());
  const std::vector<double> p = m.Classify({"sink"});
  EXPECT_NEAR(p[Index(RoomType::kBedroom)], 2.0 / 3, 1e-12);
  // Evaluated on one bedroom and one kitchen: top-1 right on the bedroom only,
  // top-3 on both (kitchen is the second most frequent).
  const EvalReport r = Evaluate(m, {{RoomType::kBedroom, "bedroom", {"x"}}, {RoomType::kKitchen, "kitchen", {"y"}}});
  EXPECT_EQ(r.n, 2);
  EXPECT_DOUBLE_EQ(r.top1, 0.5);
  EXPECT_DOUBLE_EQ(r.top3, 1.0);
  EXPECT_EQ(r.confusion[Index(RoomType::kKitchen)][Index(RoomType::kBedroom)], 1);
  EXPECT_EQ(r.correct[Index(RoomType::kBedroom)], 1);
  EXPECT_EQ(r.predicted[Index(RoomType::kBedroom)], 2);
}

TEST(EmbeddingClassifier, DistributionsAndTemperature) {
  std::vector<std::string> vocab = {"[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]", "bed", "sink", "lamp", ","};
  BertConfig c;
  c.hidden_size = 16;
  c.num_hidden_layers = 1;
  c.num_attention_heads = 2;
  c.intermediate_size = 32;
  c.max_position_embeddings = 16;
  std::shared_ptr<const SentenceEncoder> enc = SentenceEncoder::Create(c, Tokenizer(vocab), 1);
  EmbeddingClassifier e(enc, 0.1);
  const std::vector<double> p = e.Classify({"bed", "lamp"});
  ASSERT_EQ(p.size(), api::AllRoomTypes().size());
  EXPECT_NEAR(std::accumulate(p.begin(), p.end(), 0.0), 1.0, 1e-9);
  for (double v : e.Classify({})) EXPECT_NEAR(v, 1.0 / p.size(), 1e-12);
  // Batched answers are the single ones.
  const auto batch = e.ClassifyBatch({{"bed", "lamp"}, {}, {"sink"}});
  for (size_t k = 0; k < p.size(); ++k) EXPECT_NEAR(batch[0][k], p[k], 1e-6);
  const double t = e.FitTemperature(Train());
  EXPECT_GE(t, 0.005 - 1e-12);
  EXPECT_LE(t, 2.0 + 1e-9);
  EXPECT_EQ(e.temperature(), t);
  EXPECT_THROW(EmbeddingClassifier(enc, 0.0), Error);
}

}  // namespace
}  // namespace zsn::agent::sbert
