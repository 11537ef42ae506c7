#include "agent/reasoning/registry.h"

#include "agent/reasoning/cache.h"
#include "agent/reasoning/prompts.h"
#include "core/error.h"
#include "core/log.h"

namespace zsn::agent::reasoning {

BackendRegistry& Backends() {
  static BackendRegistry registry = [] {
    BackendRegistry r("reasoner");
    RegisterBuiltinBackends(r);
    return r;
  }();
  return registry;
}

std::vector<api::ParamSpec> ReasonerParams(const std::string& default_backend, const std::string& backend_help) {
  const BackendRegistry& backends = Backends();
  std::vector<api::ParamSpec> p = {
      {"reasoner", default_backend, backend_help + (backend_help.empty() ? "" : "; ") + "a backend: " + backends.KnownNames()},
      {"prompts", kPromptsDir, "the prompt templates' folder"},
      {"reasoner_cache", "", "a response cache file (JSONL; empty: none)"},
      {"reasoner_cache_mode", "replay", "record, replay or replay-only"},
  };
  for (const BackendEntry* e : backends.entries()) {
    p = api::MergeSpecs(std::move(p), e->params, "the reasoner backend " + e->name);
  }
  return p;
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

std::unique_ptr<Reasoner> MakeReasoner(const api::Params& given) {
  const std::vector<api::ParamSpec> specs = ReasonerParams();
  const api::Params p = api::Resolve(given, specs);
  const std::string backend = p.at("reasoner").text();
  const BackendEntry& entry = Backends().Get(backend);
  std::unique_ptr<Reasoner> base = entry.make(p);
  const std::string cache = p.at("reasoner_cache").text();
  const std::string mode = p.at("reasoner_cache_mode").text();
  CacheConfig cc;
  cc.mode = CacheModeFromName(mode);  // a bad mode is an error even without a file
  if (!cache.empty()) {
    cc.path = cache;
    cc.prompts = p.at("prompts").text();
    base = CachedReasoner::Make(std::move(base), cc);
  }
  if (entry.falls_back || (!cache.empty() && mode == "replay-only")) {
    return std::make_unique<FallbackReasoner>(std::move(base), Backends().Get("embedded").make(p));
  }
  return base;
}

}  // namespace zsn::agent::reasoning
