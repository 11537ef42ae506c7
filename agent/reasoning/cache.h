// A response cache around any reasoner (backend "cache"): a suite run against
// a real MLLM is recorded and replayed byte-identically offline, and the cache
// file can be shipped with the results.
//
// Key: a 128-bit hash (hex) of the inner backend's name, the system and user
// prompt text and the picture bytes. File: one JSON object per line
//   {"key": ..., "backend": ..., "question": ..., "prompt": ..., "reply":
//    {"ranked": [...], "reason": ...}, "failed": false, "status": "",
//    "prompt_tokens": 0, "completion_tokens": 0}
// appended and flushed per answer, shared by every worker of the process
// (one lock per file). A later line for a key wins; a last line cut short by
// a crash is dropped. Failures are recorded too, so a replay repeats them.
// Modes:
//   record       always ask the backend, append what it says;
//   replay       the recorded reply; a miss asks the backend and is appended;
//   replay-only  the recorded reply; a miss is a failed reply ("cache miss").
#pragma once

#include <memory>
#include <string>

#include "agent/reasoning/prompts.h"
#include "agent/reasoning/reasoner.h"

namespace zsn::agent::reasoning {

enum class CacheMode { kRecord, kReplay, kReplayOnly };
// "record", "replay", "replay-only"; others are errors naming the known ones.
CacheMode CacheModeFromName(const std::string& name);

struct CacheConfig {
  std::string path;                    // the JSONL file (made, with its folder, when missing)
  CacheMode mode = CacheMode::kReplay;
  std::string prompts = kPromptsDir;   // the prompt templates the key is made of
};

class CachedReasoner final : public Reasoner {
 public:
  // Reads the file (a bad line is a FormatError naming file and line).
  static std::unique_ptr<CachedReasoner> Make(std::unique_ptr<Reasoner> inner, const CacheConfig& config);
  void Reset(uint64_t seed) override { inner_->Reset(seed); }
  Reply Ask(const Request& request) override;
  std::string name() const override { return inner_->name(); }
  bool wants_pictures() const override { return inner_->wants_pictures(); }
  bool gives_chances() const override { return inner_->gives_chances(); }
  // The key of a request (for tests and tools).
  std::string Key(const Request& request) const;

  struct Store;  // the process's entries of one file

 private:
  CachedReasoner(std::unique_ptr<Reasoner> inner, const CacheConfig& config, std::shared_ptr<Store> store);
  std::string Key(const Request& request, const std::string& user_prompt) const;
  std::unique_ptr<Reasoner> inner_;
  CacheConfig config_;
  PromptSet prompts_;
  std::shared_ptr<Store> store_;
};

}  // namespace zsn::agent::reasoning
