#include "agent/eam/room_classifiers.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "sim/api/error.h"
#include "sim/api/taxonomy.h"

namespace zsn::agent::eam {
namespace {

int Top(const std::vector<double>& p) { return static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin()); }

TEST(RoomClassifiers, EachShippedOneLoadsByNameAndClassifies) {
  for (const std::string name : {"sbert", "sbert-base", "naive-bayes", "reasoner"}) {
    SCOPED_TRACE(name);
    const auto c = LoadRoomClassifier(name).scene;
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->name(), name);
    const std::vector<double> p = c->Classify({"bed", "chest of drawers"});
    ASSERT_EQ(p.size(), static_cast<size_t>(api::kNumRoomTypes));
    double s = 0.0;
    for (double x : p) s += x;
    EXPECT_NEAR(s, 1.0, 1e-6);
    EXPECT_EQ(LoadRoomClassifier(name).scene, c);  // loaded once, shared
  }
  // The trained ones know a bedroom and a kitchen when they see one.
  for (const std::string name : {"sbert", "naive-bayes", "reasoner"}) {
    SCOPED_TRACE(name);
    const auto c = LoadRoomClassifier(name).scene;
    EXPECT_EQ(Top(c->Classify({"bed", "chest of drawers"})), static_cast<int>(api::RoomType::kBedroom));
    EXPECT_EQ(Top(c->Classify({"refrigerator", "stove", "counter"})), static_cast<int>(api::RoomType::kKitchen));
  }
}

// The loaded encoders keep their answers for the process (a memo shared by
// the workers): asked again, or asked after other descriptions, they answer
// exactly what the bare encoder does.
TEST(RoomClassifiers, TheSharedMemoAnswersWhatTheEncoderDoes) {
  const auto memo = LoadRoomClassifier("sbert").scene;
  const auto bare = LoadEmbeddingClassifier(ClassifierPaths{}.sbert, "sbert");
  const std::vector<std::vector<std::string>> scenes = {
      {"bed", "chest of drawers"}, {"refrigerator", "stove", "counter"}, {"toilet"}, {"bed", "chest of drawers"}};
  for (int round = 0; round < 2; ++round) {
    for (const auto& s : scenes) EXPECT_EQ(memo->Classify(s), bare->Classify(s));
  }
}

TEST(RoomClassifiers, UnknownNamesAndMissingFilesAreErrors) {
  try {
    LoadRoomClassifier("glip");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sbert-base"), std::string::npos) << e.what();
  }
  ClassifierPaths missing;
  missing.naive_bayes = "/nonexistent/naive_bayes.json";
  EXPECT_THROW(LoadRoomClassifier("naive-bayes", missing), Error);
  missing.commonsense = "/nonexistent/commonsense.json";
  EXPECT_THROW(LoadRoomClassifier("reasoner", missing), Error);
}

}  // namespace
}  // namespace zsn::agent::eam
