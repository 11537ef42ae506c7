// The openai backend against a real HTTP server on 127.0.0.1 (cpp-httplib)
// that speaks the chat-completions protocol and misbehaves on request.
#include "agent/reasoning/openai.h"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "agent/reasoning/registry.h"
#include "core/error.h"
#include "core/file_io.h"
#include "tests/agent/reasoning/chat_endpoint.h"

namespace zsn::agent::reasoning {
namespace {

using nlohmann::json;
using testing::Completion;
constexpr const char* kSecret = "sk-test-7f3a9c-never-print-me";

const char* const kGood = R"({"ranked": [{"id": 2, "score": 0.8}, {"id": 1, "score": 0.1}], "reason": "a bathroom"})";

// One scripted answer per request, in order (the last repeats).
struct Script {
  int status = 200;
  std::string body;
  double delay_s = 0.0;
};

// Answers from a script, recording what was asked.
class FakeEndpoint {
 public:
  explicit FakeEndpoint(std::vector<Script> script)
      : script_(std::move(script)), endpoint_([this](const httplib::Request& req, httplib::Response& res) {
          Script s;
          {
            std::lock_guard<std::mutex> lock(mutex_);
            s = script_[std::min(requests_.size(), script_.size() - 1)];
            requests_.push_back(req.body);
            auth_.push_back(req.get_header_value("Authorization"));
          }
          if (s.delay_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(s.delay_s));
          res.status = s.status;
          res.set_content(s.body, "application/json");
        }) {}
  std::string url() const { return endpoint_.url(); }
  size_t requests() {
    std::lock_guard<std::mutex> lock(mutex_);
    return requests_.size();
  }
  json request(size_t i) {
    std::lock_guard<std::mutex> lock(mutex_);
    return json::parse(requests_.at(i));
  }
  std::string auth(size_t i) {
    std::lock_guard<std::mutex> lock(mutex_);
    return auth_.at(i);
  }

 private:
  std::mutex mutex_;
  std::vector<Script> script_;
  std::vector<std::string> requests_, auth_;
  testing::ChatEndpoint endpoint_;  // last: stopped before the state it reads goes
};

Request TwoFrontiers() {
  Request q;
  q.question = Question::kFrontiers;
  q.target = api::ObjectCategory::kToilet;
  for (int i = 1; i <= 2; ++i) {
    Candidate c;
    c.id = i;
    c.path_length = 2.0 * i;
    c.rooms.assign(api::kNumRoomTypes, 0.0);
    c.rooms[static_cast<int>(i == 2 ? api::RoomType::kBathroom : api::RoomType::kKitchen)] = 1.0;
    q.candidates.push_back(c);
  }
  q.pictures.push_back({"eam", {0x89, 'P', 'N', 'G'}});
  return q;
}

OpenAiConfig Config(const FakeEndpoint& e) {
  setenv("ZSN_TEST_LLM_KEY", kSecret, 1);
  OpenAiConfig c;
  c.base_url = e.url();
  c.model = "test-vlm";
  c.api_key_env = "ZSN_TEST_LLM_KEY";
  c.timeout_s = 2.0;
  c.max_retries = 2;
  c.backoff_s = 0.01;
  return c;
}

void ExpectNoSecret(const Reply& r) {
  EXPECT_EQ(r.status.find(kSecret), std::string::npos);
  EXPECT_EQ(r.reason.find(kSecret), std::string::npos);
}

TEST(OpenAiReasoner, AsksWithPromptPicturesAndKeyAndReadsTheReply) {
  FakeEndpoint e({{200, Completion(kGood)}});
  auto r = OpenAiReasoner::Make(Config(e));
  const Reply a = r->Ask(TwoFrontiers());
  ASSERT_FALSE(a.failed) << a.status;
  ASSERT_EQ(a.ranked.size(), 2u);
  EXPECT_EQ(a.ranked[0].id, 2);
  EXPECT_EQ(a.reason, "a bathroom");
  EXPECT_EQ(a.prompt_tokens, 120);
  EXPECT_EQ(a.completion_tokens, 30);
  ASSERT_EQ(e.requests(), 1u);
  const json body = e.request(0);
  EXPECT_EQ(body["model"], "test-vlm");
  EXPECT_EQ(body["messages"][0]["role"], "system");
  const json& user = body["messages"][1]["content"];
  EXPECT_NE(user[0]["text"].get<std::string>().find("- frontier 2: 4.0 m away; rooms around it: bathroom 1.00"),
            std::string::npos);
  EXPECT_EQ(user[1]["image_url"]["url"], "data:image/png;base64," + Base64({0x89, 'P', 'N', 'G'}));
  EXPECT_EQ(e.auth(0), std::string("Bearer ") + kSecret);
  EXPECT_EQ(body.dump().find(kSecret), std::string::npos) << "the key is in the header only";
}

TEST(OpenAiReasoner, RateLimitsAndServerErrorsAreRetriedWithBackoff) {
  FakeEndpoint e({{429, "{}"}, {500, "{}"}, {200, Completion(kGood)}});
  const Reply a = OpenAiReasoner::Make(Config(e))->Ask(TwoFrontiers());
  EXPECT_FALSE(a.failed) << a.status;
  EXPECT_EQ(e.requests(), 3u);
}

TEST(OpenAiReasoner, RetriesAreBoundedAndOtherHttpErrorsFailAtOnce) {
  FakeEndpoint busy({{503, "{}"}});
  const Reply a = OpenAiReasoner::Make(Config(busy))->Ask(TwoFrontiers());
  EXPECT_TRUE(a.failed);
  EXPECT_EQ(a.status, "http 503");
  EXPECT_EQ(busy.requests(), 3u);  // one attempt and two retries
  FakeEndpoint denied({{401, R"({"error": "bad key"})"}});
  const Reply b = OpenAiReasoner::Make(Config(denied))->Ask(TwoFrontiers());
  EXPECT_TRUE(b.failed);
  EXPECT_EQ(b.status, "http 401");
  EXPECT_EQ(denied.requests(), 1u);
  ExpectNoSecret(b);
}

TEST(OpenAiReasoner, ASlowEndpointTimesOutInsteadOfHanging) {
  FakeEndpoint e({{200, Completion(kGood), 1.0}});
  OpenAiConfig c = Config(e);
  c.timeout_s = 0.2;
  c.max_retries = 1;
  const Reply a = OpenAiReasoner::Make(c)->Ask(TwoFrontiers());
  EXPECT_TRUE(a.failed);
  EXPECT_EQ(a.status, "timeout");
  // Each attempt gave up at its timeout: the first and one retry, each
  // answered late by the server (no wall-clock bound: the count says it).
  EXPECT_EQ(e.requests(), 2u);
}

TEST(OpenAiReasoner, NoServerIsAFailureNotAHang) {
  OpenAiConfig c;
  c.base_url = "http://127.0.0.1:1/v1";  // nothing listens on port 1
  c.model = "m";
  c.max_retries = 1;
  c.backoff_s = 0.01;
  c.timeout_s = 1.0;
  const Reply a = OpenAiReasoner::Make(c)->Ask(TwoFrontiers());
  EXPECT_TRUE(a.failed);
  EXPECT_EQ(a.status.rfind("no answer: ", 0), 0u) << a.status;
}

TEST(OpenAiReasoner, AMalformedReplyGetsOneRepairRequest) {
  FakeEndpoint e({{200, Completion("Frontier 2 looks like a bathroom.")}, {200, Completion(kGood)}});
  const Reply a = OpenAiReasoner::Make(Config(e))->Ask(TwoFrontiers());
  EXPECT_FALSE(a.failed) << a.status;
  ASSERT_EQ(e.requests(), 2u);
  const json repair = e.request(1)["messages"];
  ASSERT_EQ(repair.size(), 4u);
  EXPECT_EQ(repair[2]["role"], "assistant");
  EXPECT_EQ(repair[2]["content"], "Frontier 2 looks like a bathroom.");
  EXPECT_NE(repair[3]["content"].get<std::string>().find("could not be read (not JSON)"), std::string::npos);
  EXPECT_EQ(a.prompt_tokens, 240);  // both exchanges counted
}

TEST(OpenAiReasoner, TwoMalformedRepliesOrATruncatedBodyFail) {
  FakeEndpoint e({{200, Completion(R"({"ranked": [{"id": 9}]})")}});
  const Reply a = OpenAiReasoner::Make(Config(e))->Ask(TwoFrontiers());
  EXPECT_TRUE(a.failed);
  EXPECT_EQ(a.status, "malformed reply: id 9 is not a candidate");
  EXPECT_EQ(e.requests(), 2u);
  const std::string whole = Completion(kGood);
  FakeEndpoint cut({{200, whole.substr(0, whole.size() / 2)}});
  const Reply b = OpenAiReasoner::Make(Config(cut))->Ask(TwoFrontiers());
  EXPECT_TRUE(b.failed);
  EXPECT_EQ(b.status, "malformed reply: the response is not a chat completion");
  EXPECT_EQ(cut.requests(), 2u);
}

TEST(OpenAiReasoner, AKeyVariableNamedButUnsetIsAnErrorNamingTheVariable) {
  unsetenv("ZSN_TEST_NO_SUCH_KEY");
  OpenAiConfig c;
  c.base_url = "http://127.0.0.1:1/v1";
  c.model = "m";
  c.api_key_env = "ZSN_TEST_NO_SUCH_KEY";
  try {
    OpenAiReasoner::Make(c);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ZSN_TEST_NO_SUCH_KEY"), std::string::npos);
  }
}

TEST(OpenAiReasoner, FailuresFallBackToTheEmbeddedReasonerAndReplayOffline) {
  const std::filesystem::path cache = std::filesystem::temp_directory_path() / "zsn_openai_test" / "cache.jsonl";
  std::filesystem::remove_all(cache.parent_path());
  Request ok = TwoFrontiers();
  Request down = TwoFrontiers();
  down.target = api::ObjectCategory::kBed;
  Reply recorded_ok, recorded_down;
  {
    // The endpoint answers the first question and fails the second (500 thrice).
    FakeEndpoint e({{200, Completion(kGood)}, {500, "{}"}});
    const OpenAiConfig c = Config(e);
    auto r = MakeReasoner({{"reasoner", "openai"},
                           {"llm_base_url", c.base_url},
                           {"llm_model", c.model},
                           {"llm_api_key_env", c.api_key_env},
                           {"llm_timeout_s", c.timeout_s},
                           {"llm_retries", c.max_retries},
                           {"llm_backoff_s", c.backoff_s},
                           {"reasoner_cache", cache.string()},
                           {"reasoner_cache_mode", "record"}});
    recorded_ok = r->Ask(ok);
    recorded_down = r->Ask(down);
  }
  EXPECT_FALSE(recorded_ok.failed);
  EXPECT_TRUE(recorded_down.failed);
  EXPECT_TRUE(recorded_down.fallback);
  EXPECT_EQ(recorded_down.status, "http 500");
  ASSERT_FALSE(recorded_down.ranked.empty());  // the embedded reasoner's answer
  // Offline: no server; replay-only gives the same replies, fallbacks included.
  auto replay = MakeReasoner({{"reasoner", "openai"},
                               {"llm_base_url", "http://127.0.0.1:1/v1"},
                               {"llm_model", "test-vlm"},
                               {"reasoner_cache", cache.string()},
                               {"reasoner_cache_mode", "replay-only"}});
  const Reply a = replay->Ask(ok), b = replay->Ask(down);
  EXPECT_TRUE(a.cache_hit);
  ASSERT_EQ(a.ranked.size(), recorded_ok.ranked.size());
  for (size_t i = 0; i < a.ranked.size(); ++i) {
    EXPECT_EQ(a.ranked[i].id, recorded_ok.ranked[i].id);
    EXPECT_EQ(a.ranked[i].score, recorded_ok.ranked[i].score);
  }
  EXPECT_TRUE(b.fallback);
  ASSERT_EQ(b.ranked.size(), recorded_down.ranked.size());
  for (size_t i = 0; i < b.ranked.size(); ++i) EXPECT_EQ(b.ranked[i].id, recorded_down.ranked[i].id);
  EXPECT_EQ(api::ReadFile(cache.string()).find(kSecret), std::string::npos) << "the key is never in the cache";
}

}  // namespace
}  // namespace zsn::agent::reasoning
