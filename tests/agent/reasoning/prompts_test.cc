#include "agent/reasoning/prompts.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"

namespace zsn::agent::reasoning {
namespace {

Request TwoFrontiers() {
  Request q;
  q.question = Question::kFrontiers;
  q.target = api::ObjectCategory::kToilet;
  q.likely_rooms = {api::RoomType::kBathroom, api::RoomType::kToilet};
  q.robot_room = api::RoomType::kHallway;
  Candidate a;
  a.id = 1;
  a.path_length = 3.25;
  a.rooms.assign(api::kNumRoomTypes, 0.0);
  a.rooms[static_cast<int>(api::RoomType::kBathroom)] = 0.7;
  a.rooms[static_cast<int>(api::RoomType::kHallway)] = 0.3;
  a.objects = {api::ObjectCategory::kSink};
  Candidate b;
  b.id = 2;
  b.path_length = 8.0;
  q.candidates = {a, b};
  return q;
}

TEST(Prompts, TheEnvironmentPromptListsTheFrontiers) {
  const PromptSet p = PromptSet::Load(kPromptsDir);
  const std::string text = RenderPrompt(p, TwoFrontiers());
  EXPECT_NE(text.find("The robot must find a toilet; it is most likely in a bathroom or a toilet."), std::string::npos)
      << text;
  EXPECT_NE(text.find("The robot is now in: hallway."), std::string::npos) << text;
  EXPECT_NE(text.find("- frontier 1: 3.2 m away; rooms around it: bathroom 0.70, hallway 0.30; objects seen near it: sink\n"
                      "- frontier 2: 8.0 m away; rooms around it: unknown; objects seen near it: nothing recognised"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("{{"), std::string::npos);
}

TEST(Prompts, MissingFilesAndUnknownFieldsAreErrors) {
  EXPECT_THROW(PromptSet::Load("no/such/folder"), IoError);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "zsn_prompts_test";
  std::filesystem::create_directories(dir);
  for (const char* f : {"system", "rooms", "frontiers", "objects", "classify", "choose_text"}) {
    std::ofstream(dir / (std::string(f) + ".txt")) << "find a {{target}}";
  }
  EXPECT_NO_THROW(PromptSet::Load(dir.string()));
  std::ofstream(dir / "objects.txt") << "find a {{tagret}}";
  try {
    PromptSet::Load(dir.string());
    FAIL() << "an unknown field was accepted";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("objects.txt: unknown field {{tagret}}"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(Prompts, RepliesAreReadStrictly) {
  const Request q = TwoFrontiers();
  std::string error;
  std::optional<Reply> r = ParseReply(R"({"ranked": [{"id": 2, "score": 0.9}, {"id": 1, "score": 0.2}], "reason": "r"})", q, &error);
  ASSERT_TRUE(r) << error;
  ASSERT_EQ(r->ranked.size(), 2u);
  EXPECT_EQ(r->ranked[0].id, 2);
  EXPECT_DOUBLE_EQ(r->ranked[0].score, 0.9);
  EXPECT_EQ(r->reason, "r");
  // A ```json fence around the object is read.
  r = ParseReply("```json\n{\"ranked\": [{\"id\": 1, \"score\": 1}]}\n```", q, &error);
  ASSERT_TRUE(r) << error;
  EXPECT_EQ(r->ranked[0].id, 1);
  struct Bad {
    const char* text;
    const char* error;
  };
  for (const Bad& b : {Bad{"I think frontier 2.", "not JSON"}, Bad{"[1, 2]", "not a JSON object"},
                       Bad{R"({"ranked": []})", "\"ranked\" is not a non-empty list"},
                       Bad{R"({"ranked": [{"id": 7, "score": 0.5}]})", "id 7 is not a candidate"},
                       Bad{R"({"ranked": [{"id": 1}, {"id": 1}]})", "id 1 ranked twice"},
                       Bad{R"({"ranked": [{"id": 1, "score": 3}]})", "the score of id 1 is not a number in [0, 1]"},
                       Bad{R"({"ranked": [{"id": "1"}]})", "a \"ranked\" entry without an integer \"id\""},
                       Bad{R"({"ranked": [{"id": 1, "score": 0.5)", "not JSON"}}) {
    error.clear();
    EXPECT_FALSE(ParseReply(b.text, q, &error)) << b.text;
    EXPECT_EQ(error, b.error) << b.text;
  }
}

}  // namespace
}  // namespace zsn::agent::reasoning
