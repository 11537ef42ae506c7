// The reasoner's flags, one list for every policy that asks a Reasoner
// (eam-mhr; esc with reasoner != "tables"): the backend by name, the embedded
// reasoner's tables, the response cache and the OpenAI-compatible endpoint.
#pragma once

#include <string>
#include <vector>

#include "agent/policies/policy.h"
#include "agent/reasoning/registry.h"
#include "sim/api/log.h"

namespace zsn::agent {

// `default_backend` and `backend_help` describe the `reasoner` flag (a policy
// may accept a name of its own besides the registry's, as esc's "tables").
std::vector<ParamSpec> ReasonerParams(const std::string& default_backend, const std::string& backend_help);

// The configuration those flags give (`specs` holds ReasonerParams' entries).
reasoning::ReasonerConfig ReasonerConfigFrom(const Params& p, const std::vector<ParamSpec>& specs);

// Asks `reasoner`, counts the reply into `stats` (calls, failures, fallbacks,
// cache hits, tokens) and logs its reason at debug level under `who`.
reasoning::Reply AskCounted(reasoning::Reasoner& reasoner, const reasoning::Request& request, ReasoningStats* stats,
                            spdlog::logger& log, const char* who);

}  // namespace zsn::agent
