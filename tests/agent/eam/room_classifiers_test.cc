#include "agent/eam/room_classifiers.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "agent/sbert/classifier.h"
#include "core/error.h"
#include "core/taxonomy.h"

namespace zsn::agent::eam {
namespace {

int Top(const std::vector<double>& p) { return static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin()); }

std::vector<double> Objects(const RoomClassifier& c, std::vector<std::string> names) {
  FrameEvidence e;
  e.objects = std::move(names);
  return c.Classify(e);
}

TEST(RoomClassifiers, EachShippedOneLoadsByNameAndClassifies) {
  for (const std::string name : {"sbert", "sbert-base", "naive-bayes", "reasoner"}) {
    SCOPED_TRACE(name);
    const auto c = LoadRoomClassifier(name);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->name(), name);
    EXPECT_FALSE(c->reads_pixels());
    const std::vector<double> p = Objects(*c, {"bed", "chest of drawers"});
    ASSERT_EQ(p.size(), static_cast<size_t>(api::kNumRoomTypes));
    double s = 0.0;
    for (double x : p) s += x;
    EXPECT_NEAR(s, 1.0, 1e-6);
    EXPECT_EQ(LoadRoomClassifier(name), c);  // loaded once, shared
  }
  // The trained ones know a bedroom and a kitchen when they see one.
  for (const std::string name : {"sbert", "naive-bayes", "reasoner"}) {
    SCOPED_TRACE(name);
    const auto c = LoadRoomClassifier(name);
    EXPECT_EQ(Top(Objects(*c, {"bed", "chest of drawers"})), static_cast<int>(api::RoomType::kBedroom));
    EXPECT_EQ(Top(Objects(*c, {"refrigerator", "stove", "counter"})), static_cast<int>(api::RoomType::kKitchen));
  }
}

// The loaded encoders keep their answers for the process (a memo shared by
// the workers): asked again, or asked after other descriptions, they answer
// exactly what the bare encoder does.
TEST(RoomClassifiers, TheSharedMemoAnswersWhatTheEncoderDoes) {
  const auto memo = LoadRoomClassifier("sbert");
  const auto bare = LoadEmbeddingClassifier("agent/sbert/models/rooms", "sbert");
  const std::vector<std::vector<std::string>> scenes = {
      {"bed", "chest of drawers"}, {"refrigerator", "stove", "counter"}, {"toilet"}, {"bed", "chest of drawers"}};
  for (int round = 0; round < 2; ++round) {
    for (const auto& s : scenes) EXPECT_EQ(Objects(*memo, s), bare->Classify(s));
  }
}

TEST(RoomClassifiers, UnknownNamesAndMissingFilesAreErrors) {
  try {
    LoadRoomClassifier("glip");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sbert-base"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadRoomClassifier({{"room_classifier", "naive-bayes"}, {"naive_bayes_model", "/nonexistent/naive_bayes.json"}}),
               Error);
  EXPECT_THROW(LoadRoomClassifier({{"room_classifier", "reasoner"}, {"classifier_tables", "/nonexistent/commonsense.json"}}),
               Error);
}

// Each kind's own flags are the EAM's: listed once, with the kind's defaults.
TEST(RoomClassifiers, EachKindDeclaresItsFlags) {
  const std::vector<api::ParamSpec> p = RoomClassifierParams();
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p.front().name, "room_classifier");
  EXPECT_EQ(p.front().default_value.text(), "sbert");
  for (const ClassifierEntry* e : RoomClassifiers().entries()) {
    for (const api::ParamSpec& s : e->params) {
      const auto it = std::find_if(p.begin(), p.end(), [&](const api::ParamSpec& x) { return x.name == s.name; });
      ASSERT_NE(it, p.end()) << s.name;
      EXPECT_EQ(it->default_value, s.default_value) << s.name;
      EXPECT_EQ(it->help, s.help) << s.name;
    }
  }
  // The shipped models' paths are the defaults.
  auto default_of = [&](const std::string& name) {
    const auto it = std::find_if(p.begin(), p.end(), [&](const api::ParamSpec& x) { return x.name == name; });
    return it == p.end() ? std::string("(none)") : it->default_value.text();
  };
  EXPECT_EQ(default_of("sbert_model"), "agent/sbert/models/rooms");
  EXPECT_EQ(default_of("visual_model"), "agent/eam/models/visual_room");
  EXPECT_EQ(default_of("classifier_tables"), "agent/reasoning/models/commonsense.json");
  const std::vector<std::string> names = RoomClassifiers().names();
  for (const char* want : {"naive-bayes", "reasoner", "sbert", "sbert-base", "visual"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  }
}

}  // namespace
}  // namespace zsn::agent::eam
