#include "agent/policies/policy.h"

#include "agent/policies/strategies.h"
#include "core/error.h"

namespace zsn::agent {

std::unique_ptr<Policy> PolicyRegistry::Make(const std::string& name, const Params& params) const {
  const PolicyEntry& e = entries_.Get(name);
  api::CheckParams(params, e.params, "policy '" + name + "'");
  return e.make(api::Resolve(params, e.params));
}

PolicyRegistry& PolicyRegistry::Default() {
  static PolicyRegistry registry = [] {
    PolicyRegistry r;
    RegisterBuiltinPolicies(r);
    for (const StrategyEntry* s : Strategies().entries()) r.Add(LoopPolicy(*s));
    return r;
  }();
  return registry;
}

}  // namespace zsn::agent
