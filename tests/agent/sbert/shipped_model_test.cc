// The shipped models load and name obvious rooms; the quality figures come
// from `zsonbench eval sbert` (docs/sbert.md), not from here.
#include <gtest/gtest.h>

#include "tests/agent/sbert/one_thread.h"

#include <algorithm>
#include <filesystem>

#include "agent/sbert/classifier.h"

namespace zsn::agent::sbert {
namespace {

api::RoomType Top(const SceneClassifier& c, const std::vector<std::string>& objects) {
  const auto p = c.Classify(objects);
  return api::AllRoomTypes()[static_cast<size_t>(std::max_element(p.begin(), p.end()) - p.begin())];
}

TEST(ShippedModel, NamesObviousRooms) {
  const std::string dir = "agent/sbert/models/rooms";
  ASSERT_TRUE(std::filesystem::exists(dir + "/model.safetensors")) << "the shipped model is missing";
  std::shared_ptr<const SentenceEncoder> enc = SentenceEncoder::Load(dir);
  const EmbeddingClassifier c(enc, 0.1);
  EXPECT_EQ(Top(c, {"bed", "pillow", "nightstand", "lamp"}), api::RoomType::kBedroom);
  EXPECT_EQ(Top(c, {"toilet", "sink", "bathtub", "mirror", "towel"}), api::RoomType::kBathroom);
  EXPECT_EQ(Top(c, {"stove", "refrigerator", "counter", "cabinet", "sink"}), api::RoomType::kKitchen);
  EXPECT_EQ(enc->dim(), 128);
  EXPECT_TRUE(std::filesystem::exists("agent/sbert/models/base/model.safetensors"));
}

}  // namespace
}  // namespace zsn::agent::sbert
