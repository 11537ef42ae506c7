#include "agent/policies/policy.h"

#include "agent/policies/frontier_policy.h"
#include "sim/api/error.h"

namespace zsn::agent {

void PolicyRegistry::Add(PolicyEntry entry) { entries_.push_back(std::move(entry)); }

const PolicyEntry* PolicyRegistry::Find(const std::string& name) const {
  for (const PolicyEntry& e : entries_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::unique_ptr<Policy> PolicyRegistry::Make(const std::string& name, const Params& params) const {
  const PolicyEntry* e = Find(name);
  if (!e) {
    std::string known;
    for (const PolicyEntry& x : entries_) known += (known.empty() ? "" : ", ") + x.name;
    throw Error("unknown policy '" + name + "' (known: " + known + ")");
  }
  for (const auto& [key, value] : params) {
    (void)value;
    bool declared = false;
    for (const ParamSpec& p : e->params) declared |= p.name == key;
    if (!declared) throw Error("policy '" + name + "' has no parameter '" + key + "'");
  }
  return e->make(params);
}

double Param(const Params& given, const std::vector<ParamSpec>& specs, const std::string& name) {
  auto it = given.find(name);
  if (it != given.end()) return it->second;
  for (const ParamSpec& p : specs) {
    if (p.name == name) return p.default_value;
  }
  throw Error("undeclared parameter '" + name + "'");
}

const PolicyRegistry& PolicyRegistry::Default() {
  static const PolicyRegistry registry = [] {
    PolicyRegistry r;
    RegisterFrontierPolicies(r);
    return r;
  }();
  return registry;
}

}  // namespace zsn::agent
