// Reasoners by name, for suite files: "embedded" (default), "openai",
// "random"; any of them behind a response cache when a cache file is given.
// An "openai" reasoner answers through a fallback: a failed reply (timeout,
// HTTP error, malformed, cache miss in replay-only) is recorded and the
// embedded reasoner answers instead (the reply says `fallback`).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agent/reasoning/cache.h"
#include "agent/reasoning/embedded.h"
#include "agent/reasoning/openai.h"
#include "agent/reasoning/reasoner.h"

namespace zsn::agent::reasoning {

struct ReasonerConfig {
  std::string backend = "embedded";  // embedded, openai, random
  EmbeddedConfig embedded;
  OpenAiConfig openai;
  std::string cache;                 // a response cache file ("": none)
  std::string cache_mode = "replay"; // record, replay, replay-only
};

const std::vector<std::string>& ReasonerNames();

// Unknown names and modes are errors naming the known ones.
std::unique_ptr<Reasoner> MakeReasoner(const ReasonerConfig& config);

// Asks `primary`; when it fails, `fallback` answers (the reply keeps the
// failure's status and says fallback).
class FallbackReasoner final : public Reasoner {
 public:
  FallbackReasoner(std::unique_ptr<Reasoner> primary, std::unique_ptr<Reasoner> fallback)
      : primary_(std::move(primary)), fallback_(std::move(fallback)) {}
  void Reset(uint64_t seed) override {
    primary_->Reset(seed);
    fallback_->Reset(seed);
  }
  Reply Ask(const Request& request) override;
  std::string name() const override { return primary_->name(); }
  bool wants_pictures() const override { return primary_->wants_pictures(); }
  bool gives_chances() const override { return primary_->gives_chances(); }

 private:
  std::unique_ptr<Reasoner> primary_, fallback_;
};

}  // namespace zsn::agent::reasoning
