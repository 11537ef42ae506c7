#include "core/params.h"

#include <cstdio>

namespace zsn::api {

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

void CheckParams(const Params& given, const std::vector<ParamSpec>& specs, const std::string& who) {
  for (const auto& [key, value] : given) {
    const ParamSpec* spec = nullptr;
    for (const ParamSpec& p : specs) {
      if (p.name == key) spec = &p;
    }
    if (!spec) throw Error(who + " has no parameter '" + key + "'");
    if (spec->default_value.is_text() != value.is_text()) {
      throw Error(who + " parameter '" + key + "': expected " + (spec->default_value.is_text() ? "a text" : "a number") +
                  ", got '" + value.ToString() + "'");
    }
  }
}

Params Resolve(const Params& given, const std::vector<ParamSpec>& specs) {
  Params out;
  for (const ParamSpec& s : specs) {
    auto it = given.find(s.name);
    out[s.name] = it != given.end() ? it->second : s.default_value;
  }
  return out;
}

std::vector<ParamSpec> MergeSpecs(std::vector<ParamSpec> a, const std::vector<ParamSpec>& b, const std::string& b_from) {
  for (const ParamSpec& s : b) {
    bool found = false;
    for (const ParamSpec& x : a) {
      if (x.name != s.name) continue;
      if (!(x.default_value == s.default_value)) {
        throw Error("parameter '" + s.name + "' is declared twice with different defaults ('" +
                    x.default_value.ToString() + "', '" + s.default_value.ToString() + "'" +
                    (b_from.empty() ? std::string() : " by " + b_from) + ")");
      }
      found = true;
    }
    if (!found) a.push_back(s);
  }
  return a;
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

}  // namespace zsn::api
