#include "agent/reasoning/cache.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/file_io.h"

namespace zsn::agent::reasoning {
namespace {

namespace fs = std::filesystem;

Request Question2() {
  Request q;
  q.question = Question::kFrontiers;
  q.target = api::ObjectCategory::kBed;
  for (int i = 1; i <= 2; ++i) {
    Candidate c;
    c.id = i;
    c.path_length = i;
    q.candidates.push_back(c);
  }
  return q;
}

// Answers frontier 2 first and counts its calls.
std::unique_ptr<Reasoner> Counting(int* calls, bool fail = false) {
  return std::make_unique<ScriptedReasoner>([calls, fail](const Request&) {
    ++*calls;
    Reply r;
    r.ranked = {{2, 0.75, 0.5}, {1, 0.125}};  // a chance for the first, none for the second
    r.reason = "two";
    r.failed = fail;
    r.status = fail ? "http 500" : "";
    r.prompt_tokens = 10;
    return r;
  });
}

fs::path Fresh(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / "zsn_cache_test" / name;
  fs::remove_all(p.parent_path() / name);
  fs::remove(p);
  return p;
}

TEST(ResponseCache, RecordThenReplayOnlyGivesTheSameReplyWithoutTheBackend) {
  const fs::path file = Fresh("record.jsonl");
  int calls = 0;
  {
    auto rec = CachedReasoner::Make(Counting(&calls), {file.string(), CacheMode::kRecord});
    const Reply a = rec->Ask(Question2());
    EXPECT_FALSE(a.cache_hit);
    EXPECT_EQ(calls, 1);
  }
  const std::string line = api::ReadFile(file.string());
  EXPECT_NE(line.find("\"question\":\"frontiers\""), std::string::npos) << line;
  EXPECT_NE(line.find("- frontier 1: 1.0 m away"), std::string::npos) << "the prompt is in the file: " << line;
  int other = 0;
  auto replay = CachedReasoner::Make(Counting(&other), {file.string(), CacheMode::kReplayOnly});
  const Reply b = replay->Ask(Question2());
  EXPECT_EQ(other, 0);
  EXPECT_TRUE(b.cache_hit);
  ASSERT_EQ(b.ranked.size(), 2u);
  EXPECT_EQ(b.ranked[0].id, 2);
  EXPECT_EQ(b.ranked[0].score, 0.75);
  EXPECT_EQ(b.ranked[0].chance, 0.5);
  EXPECT_LT(b.ranked[1].chance, 0.0) << "none recorded, none replayed";
  EXPECT_EQ(b.reason, "two");
  EXPECT_EQ(b.prompt_tokens, 10);
  // Another question misses: a failure in replay-only, an answer (appended) in replay.
  Request q = Question2();
  q.target = api::ObjectCategory::kSofa;
  const Reply miss = replay->Ask(q);
  EXPECT_TRUE(miss.failed);
  EXPECT_EQ(miss.status, "cache miss");
  auto lenient = CachedReasoner::Make(Counting(&other), {file.string(), CacheMode::kReplay});
  EXPECT_FALSE(lenient->Ask(q).cache_hit);
  EXPECT_EQ(other, 1);
  EXPECT_TRUE(lenient->Ask(q).cache_hit);
  EXPECT_EQ(other, 1);
}

TEST(ResponseCache, FailuresAreRecordedSoAReplayRepeatsThem) {
  const fs::path file = Fresh("failures.jsonl");
  int calls = 0;
  CachedReasoner::Make(Counting(&calls, true), {file.string(), CacheMode::kRecord})->Ask(Question2());
  const Reply r = CachedReasoner::Make(Counting(&calls), {file.string(), CacheMode::kReplayOnly})->Ask(Question2());
  EXPECT_TRUE(r.failed);
  EXPECT_EQ(r.status, "http 500");
  EXPECT_EQ(calls, 1);
}

TEST(ResponseCache, KeysDependOnBackendPromptAndPictures) {
  int calls = 0;
  const fs::path file = Fresh("keys.jsonl");
  auto a = CachedReasoner::Make(Counting(&calls), {file.string(), CacheMode::kReplay});
  Request q = Question2();
  const std::string k0 = a->Key(q);
  EXPECT_EQ(k0.size(), 32u);
  EXPECT_EQ(a->Key(q), k0);
  q.pictures.push_back({"eam", {1, 2, 3}});
  const std::string k1 = a->Key(q);
  EXPECT_NE(k1, k0);
  q.pictures[0].png[2] = 4;
  EXPECT_NE(a->Key(q), k1);
  q = Question2();
  q.candidates[0].path_length = 1.5;
  EXPECT_NE(a->Key(q), k0);
}

TEST(ResponseCache, ACutLastLineIsDroppedAndABadLineIsAnError) {
  const fs::path file = Fresh("cut.jsonl");
  int calls = 0;
  CachedReasoner::Make(Counting(&calls), {file.string(), CacheMode::kRecord})->Ask(Question2());
  const std::string whole = api::ReadFile(file.string());
  { std::ofstream(file, std::ios::app) << "{\"key\": \"abc\", \"rep"; }
  auto again = CachedReasoner::Make(Counting(&calls), {file.string(), CacheMode::kReplayOnly});
  EXPECT_TRUE(again->Ask(Question2()).cache_hit);
  EXPECT_EQ(api::ReadFile(file.string()), whole);
  again.reset();
  const fs::path bad = Fresh("bad.jsonl");
  { std::ofstream(bad) << "not json\n"; }
  try {
    CachedReasoner::Make(Counting(&calls), {bad.string(), CacheMode::kReplay});
    FAIL() << "a bad line was accepted";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.jsonl:1: not JSON"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CacheModeFromName("playback"), Error);
}

}  // namespace
}  // namespace zsn::agent::reasoning
