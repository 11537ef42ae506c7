// Reasoners by name, for suite files: the backends registered in this folder
// (embedded, the default; openai; random: each one file with a zsn_part line
// in CMakeLists.txt) and any added with Backends().Add; any of them behind a
// response cache when a cache file is given. A backend that `falls_back` (a
// remote endpoint: openai) answers through a fallback: a failed reply
// (timeout, HTTP error, malformed, cache miss in replay-only) is recorded and
// the embedded reasoner answers instead (the reply says `fallback`); so does
// any backend behind a replay-only cache.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agent/reasoning/reasoner.h"
#include "core/params.h"
#include "core/registry.h"

namespace zsn::agent::reasoning {

struct BackendEntry {
  std::string name;
  std::string summary;
  // Its own flags (beside reasoner, prompts and the cache's, which every
  // backend has), declared once (api::ParamTable).
  std::vector<api::ParamSpec> params;
  // Makes it from the flags' values (every declared one present).
  std::function<std::unique_ptr<Reasoner>(const api::Params&)> make;
  bool falls_back = false;  // failed replies are answered by the embedded reasoner
};
using BackendRegistry = api::NamedRegistry<BackendEntry>;

// The registry: the backends of this folder's zsn_part lines, and any added
// since (a test's fake).
BackendRegistry& Backends();
// Written by the build from the zsn_part(reasoner ...) lines.
void RegisterBuiltinBackends(BackendRegistry& registry);

// The reasoner's flags, one list for every policy that asks a Reasoner:
// `reasoner` (the backend by name; `default_backend`, and `backend_help`
// before the registered names: a policy may accept a name of its own, as
// esc's "tables"), the prompt templates, the response cache, then each
// registered backend's own flags.
std::vector<api::ParamSpec> ReasonerParams(const std::string& default_backend = "embedded",
                                           const std::string& backend_help = "");

// The reasoner the flags in `given` describe (other names in it are ignored;
// an absent flag takes its default, the backend "embedded"). Unknown
// backends and cache modes are errors naming the known ones.
std::unique_ptr<Reasoner> MakeReasoner(const api::Params& given);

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
