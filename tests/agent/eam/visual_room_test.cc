#include "agent/eam/visual_room.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>

#include <unistd.h>

#include "agent/eam/room_classifiers.h"
#include "core/error.h"
#include "core/taxonomy.h"

namespace zsn::agent::eam {
namespace {

namespace fs = std::filesystem;

api::Image<uint8_t> Frame(uint8_t r, uint8_t g, uint8_t b) {
  api::Image<uint8_t> im;
  im.width = 160;
  im.height = 120;
  im.channels = 3;
  for (int i = 0; i < im.width * im.height; ++i) im.data.insert(im.data.end(), {r, g, b});
  return im;
}

TEST(VisualRoomClassifier, PreparesChannelMajorInputInUnitRange) {
  VisualRoomConfig c;
  const std::vector<float> x = VisualRoomClassifier::Prepare(Frame(255, 0, 51), c);
  ASSERT_EQ(x.size(), static_cast<size_t>(3 * c.width * c.height));
  EXPECT_FLOAT_EQ(x[0], 1.0f);                                     // red plane first
  EXPECT_FLOAT_EQ(x[static_cast<size_t>(c.width) * c.height], 0.0f);  // then green
  EXPECT_NEAR(x[2 * static_cast<size_t>(c.width) * c.height], 0.2f, 1e-6);
  api::Image<uint8_t> grey = Frame(1, 1, 1);
  grey.channels = 1;
  EXPECT_THROW(VisualRoomClassifier::Prepare(grey, c), Error);
}

TEST(VisualRoomClassifier, SavesAndLoadsTheSameNetwork) {
  VisualRoomConfig c;
  c.channels = 4;
  const auto m = VisualRoomClassifier::Create(c, 7);
  const std::vector<double> p = m->Classify(Frame(200, 120, 40));
  ASSERT_EQ(p.size(), static_cast<size_t>(api::kNumRoomTypes));
  EXPECT_NEAR(std::accumulate(p.begin(), p.end(), 0.0), 1.0, 1e-5);
  const fs::path dir = fs::temp_directory_path() / ("zsn_visual_" + std::to_string(::getpid()));
  m->Save(dir.string());
  const auto back = VisualRoomClassifier::Load(dir.string());
  EXPECT_EQ(back->parameters(), m->parameters());
  const std::vector<double> q = back->Classify(Frame(200, 120, 40));
  for (size_t k = 0; k < p.size(); ++k) EXPECT_NEAR(p[k], q[k], 1e-6);
  // Another seed is another network.
  EXPECT_NE(VisualRoomClassifier::Create(c, 8)->Classify(Frame(200, 120, 40)), p);
  fs::remove(dir / "model.safetensors");
  EXPECT_THROW(VisualRoomClassifier::Load(dir.string()), Error);
  fs::remove_all(dir);
  EXPECT_THROW(VisualRoomClassifier::Load(dir.string()), Error);
}

TEST(VisualRoomClassifier, TheShippedOneLoadsByName) {
  const std::shared_ptr<const RoomClassifier> c = LoadRoomClassifier("visual");
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->reads_pixels());
  EXPECT_EQ(c->name(), "visual");
  const api::Image<uint8_t> frame = Frame(128, 128, 128);
  FrameEvidence e;
  e.rgb = &frame;
  const std::vector<double> p = c->Classify(e);
  EXPECT_EQ(p, VisualRoomClassifier::Load("agent/eam/models/visual_room")->Classify(frame));
  EXPECT_NEAR(std::accumulate(p.begin(), p.end(), 0.0), 1.0, 1e-5);
}

}  // namespace
}  // namespace zsn::agent::eam
