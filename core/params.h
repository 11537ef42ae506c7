// Parameters of a swappable part (a policy, a goal strategy, a reasoner
// backend, a room classifier), declared once: a ParamTable names each field
// of the part's config struct with its help, and that one declaration gives
// the specs (names, defaults from the struct's own, help: what `zsonbench
// policies` lists, what configs.json records, what a suite's unknown keys are
// checked against) and fills the struct from a suite's values (Bind).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/error.h"

namespace zsn::api {

// A parameter's value: a number, or a text (a model folder, a backend name).
// A parameter's kind is its default's; a value of the other kind is an error
// naming the parameter.
class ParamValue {
 public:
  ParamValue() = default;
  template <typename T, typename = std::enable_if_t<std::is_arithmetic_v<T>>>
  ParamValue(T number) : number_(static_cast<double>(number)) {}  // NOLINT: implicit by design
  ParamValue(const char* text) : text_(text), is_text_(true) {}   // NOLINT
  ParamValue(std::string text) : text_(std::move(text)), is_text_(true) {}  // NOLINT
  bool is_text() const { return is_text_; }
  double number() const { return number_; }
  const std::string& text() const { return text_; }
  // "%.6f" for a number (as results files write numbers), the text as it is.
  std::string ToString() const;
  // A number when `s` reads wholly as one, else a text.
  static ParamValue Parse(const std::string& s);
  bool operator==(const ParamValue& o) const {
    return is_text_ == o.is_text_ && (is_text_ ? text_ == o.text_ : number_ == o.number_);
  }

 private:
  double number_ = 0.0;
  std::string text_;
  bool is_text_ = false;
};

struct ParamSpec {
  std::string name;
  ParamValue default_value;
  std::string help;
};

using Params = std::map<std::string, ParamValue>;

// Errors (naming `who`) for a given name that `specs` does not declare, or a
// value of the wrong kind.
void CheckParams(const Params& given, const std::vector<ParamSpec>& specs, const std::string& who);
// Every declared parameter: the given value or its default.
Params Resolve(const Params& given, const std::vector<ParamSpec>& specs);
// `a` then the entries of `b` it lacks; a name in both must have one default
// (else an error naming it and `b_from`, the part that declared `b`: two
// parts declared one flag two ways).
std::vector<ParamSpec> MergeSpecs(std::vector<ParamSpec> a, const std::vector<ParamSpec>& b,
                                  const std::string& b_from = "");

// The value of a declared parameter: the given one or its default (numbers
// and texts; CheckParams has checked the kinds).
double Param(const Params& given, const std::vector<ParamSpec>& specs, const std::string& name);
std::string TextParam(const Params& given, const std::vector<ParamSpec>& specs, const std::string& name);

// The fields of `Config` by parameter name. Each field is declared once,
// with a member pointer or, for a nested field, a function giving a
// reference to it: double, int, bool (a number, 0 or not) or std::string (a
// text).
template <typename Config>
class ParamTable {
 public:
  template <typename T>
  ParamTable& Add(std::string name, T Config::*field, std::string help) {
    return Field(std::move(name), [field](Config& c) -> T& { return c.*field; }, std::move(help));
  }
  template <typename Ref>
  ParamTable& Field(std::string name, Ref ref, std::string help) {
    using T = std::remove_reference_t<decltype(ref(std::declval<Config&>()))>;
    static_assert(std::is_same_v<T, double> || std::is_same_v<T, int> || std::is_same_v<T, bool> ||
                      std::is_same_v<T, std::string>,
                  "a parameter is a double, an int, a bool or a std::string");
    Entry e;
    e.name = std::move(name);
    e.help = std::move(help);
    e.read = [ref](const Config& c) -> ParamValue {
      return ParamValue(ref(const_cast<Config&>(c)));
    };
    e.write = [ref, n = e.name](Config& c, const ParamValue& v) {
      T& out = ref(c);
      if constexpr (std::is_same_v<T, std::string>) {
        ZSN_CHECK(v.is_text());
        out = v.text();
      } else if constexpr (std::is_same_v<T, bool>) {
        ZSN_CHECK(!v.is_text());
        out = v.number() != 0.0;
      } else {
        ZSN_CHECK(!v.is_text());
        out = static_cast<T>(v.number());
      }
    };
    entries_.push_back(std::move(e));
    return *this;
  }
  // The specs, with `defaults`' values as the defaults, in declaration order.
  std::vector<ParamSpec> Specs(const Config& defaults = Config{}) const {
    std::vector<ParamSpec> out;
    for (const Entry& e : entries_) out.push_back({e.name, e.read(defaults), e.help});
    return out;
  }
  // `defaults` with each declared field that `given` names set from it.
  Config Bind(const Params& given, Config defaults = Config{}) const {
    for (const Entry& e : entries_) {
      if (auto it = given.find(e.name); it != given.end()) e.write(defaults, it->second);
    }
    return defaults;
  }

 private:
  struct Entry {
    std::string name, help;
    std::function<ParamValue(const Config&)> read;
    std::function<void(Config&, const ParamValue&)> write;
  };
  std::vector<Entry> entries_;
};

}  // namespace zsn::api
