#include "agent/policies/policy.h"

#include "agent/policies/eam_policy.h"
#include "agent/policies/esc_policy.h"
#include "agent/policies/mhr_policy.h"
#include "agent/policies/frontier_policy.h"
#include "sim/api/error.h"

#include <cstdio>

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
    const ParamSpec* spec = nullptr;
    for (const ParamSpec& p : e->params) {
      if (p.name == key) spec = &p;
    }
    if (!spec) throw Error("policy '" + name + "' has no parameter '" + key + "'");
    if (spec->default_value.is_text() != value.is_text()) {
      throw Error("policy '" + name + "' parameter '" + key + "': expected " +
                  (spec->default_value.is_text() ? "a text" : "a number") + ", got '" + value.ToString() + "'");
    }
  }
  return e->make(params);
}

std::string ParamValue::ToString() const {
  if (is_text_) return text_;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", number_);
  return buf;
}

ParamValue ParamValue::Parse(const std::string& s) {
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size()) return ParamValue(v);
  } catch (const std::exception&) {
  }
  return ParamValue(s);
}

namespace {
const ParamValue& Lookup(const Params& given, const std::vector<ParamSpec>& specs, const std::string& name) {
  auto it = given.find(name);
  if (it != given.end()) return it->second;
  for (const ParamSpec& p : specs) {
    if (p.name == name) return p.default_value;
  }
  throw Error("undeclared parameter '" + name + "'");
}
}  // namespace

double Param(const Params& given, const std::vector<ParamSpec>& specs, const std::string& name) {
  const ParamValue& v = Lookup(given, specs, name);
  ZSN_CHECK(!v.is_text());
  return v.number();
}

std::string TextParam(const Params& given, const std::vector<ParamSpec>& specs, const std::string& name) {
  const ParamValue& v = Lookup(given, specs, name);
  ZSN_CHECK(v.is_text());
  return v.text();
}

const PolicyRegistry& PolicyRegistry::Default() {
  static const PolicyRegistry registry = [] {
    PolicyRegistry r;
    RegisterFrontierPolicies(r);
    RegisterEamPolicies(r);
    RegisterMhrPolicies(r);
    RegisterEscPolicies(r);
    return r;
  }();
  return registry;
}

}  // namespace zsn::agent
