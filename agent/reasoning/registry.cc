#include "agent/reasoning/registry.h"

#include "sim/api/error.h"
#include "sim/api/log.h"

namespace zsn::agent::reasoning {

const std::vector<std::string>& ReasonerNames() {
  static const std::vector<std::string> names = {"embedded", "openai", "random"};
  return names;
}

Reply FallbackReasoner::Ask(const Request& request) {
  Reply first = primary_->Ask(request);
  if (!first.failed) return first;
  Log("reasoning")->debug("{} failed ({}): the fallback answers", primary_->name(), first.status);
  Reply r = fallback_->Ask(request);
  r.failed = true;
  r.fallback = true;
  r.status = first.status;
  r.cache_hit = first.cache_hit;
  r.prompt_tokens += first.prompt_tokens;
  r.completion_tokens += first.completion_tokens;
  // The primary's kind of answer: a rank-only primary's tour does not mix in
  // the fallback's chances on the calls that happened to fail.
  if (!primary_->gives_chances()) {
    for (Ranked& x : r.ranked) x.chance = -1.0;
  }
  return r;
}

std::unique_ptr<Reasoner> MakeReasoner(const ReasonerConfig& c) {
  std::unique_ptr<Reasoner> base;
  if (c.backend == "embedded") {
    base = EmbeddedReasoner::Make(c.embedded);
  } else if (c.backend == "openai") {
    base = OpenAiReasoner::Make(c.openai);
  } else if (c.backend == "random") {
    base = std::make_unique<RandomReasoner>();
  } else {
    throw Error("unknown reasoner \"" + c.backend + "\" (known: embedded, openai, random)");
  }
  if (!c.cache.empty()) {
    CacheConfig cc;
    cc.path = c.cache;
    cc.mode = CacheModeFromName(c.cache_mode);
    cc.prompts = c.openai.prompts;
    base = CachedReasoner::Make(std::move(base), cc);
  } else {
    CacheModeFromName(c.cache_mode);  // a bad mode is an error even without a file
  }
  if (c.backend == "openai" || (!c.cache.empty() && c.cache_mode == "replay-only")) {
    return std::make_unique<FallbackReasoner>(std::move(base), EmbeddedReasoner::Make(c.embedded));
  }
  return base;
}

}  // namespace zsn::agent::reasoning
