#include "agent/policies/reasoner_params.h"

namespace zsn::agent {

reasoning::Reply AskCounted(reasoning::Reasoner& reasoner, const reasoning::Request& request, ReasoningStats* stats,
                            spdlog::logger& log, const char* who) {
  reasoning::Reply r = reasoner.Ask(request);
  ++stats->calls;
  stats->failures += r.failed;
  stats->fallbacks += r.fallback;
  stats->cache_hits += r.cache_hit;
  stats->tokens += r.prompt_tokens + r.completion_tokens;
  log.debug("{}{} {}: {}{}", who, reasoner.name(), reasoning::QuestionName(request.question), r.reason,
            r.failed ? " (failed: " + r.status + ")" : "");
  return r;
}

}  // namespace zsn::agent
