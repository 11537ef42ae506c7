// What every policy that asks a Reasoner (eam-mhr; esc with reasoner !=
// "tables") does with a reply: count it. The reasoner's flags are
// agent/reasoning/registry.h's ReasonerParams.
#pragma once

#include <string>
#include <vector>

#include "agent/policies/policy.h"
#include "agent/reasoning/registry.h"
#include "core/log.h"

namespace zsn::agent {

// Asks `reasoner`, counts the reply into `stats` (calls, failures, fallbacks,
// cache hits, tokens) and logs its reason at debug level under `who`.
reasoning::Reply AskCounted(reasoning::Reasoner& reasoner, const reasoning::Request& request, ReasoningStats* stats,
                            spdlog::logger& log, const char* who);

}  // namespace zsn::agent
