#include "benchmark/harness/suite.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <set>

#include <toml++/toml.h>

#include "agent/policies/policy.h"
#include "sim/api/error.h"
#include "sim/api/file_io.h"

namespace zsn::bench {
namespace {

void CheckKeys(const toml::table& t, const std::string& where, const std::set<std::string>& allowed) {
  for (const auto& [key, value] : t) {
    (void)value;
    if (!allowed.count(std::string(key.str()))) throw FormatError(where + ": unknown key '" + std::string(key.str()) + "'");
  }
}

std::string String(const toml::table& t, const char* key, const std::string& where, bool required) {
  const toml::node* n = t.get(key);
  if (!n) {
    if (required) throw FormatError(where + "." + key + ": required");
    return "";
  }
  if (!n->is_string()) throw FormatError(where + "." + key + ": expected a string");
  return n->as_string()->get();
}

double Number(const toml::table& t, const char* key, const std::string& where, double fallback) {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  if (!n->is_number()) throw FormatError(where + "." + key + ": expected a number");
  const double v = n->value<double>().value();
  if (!std::isfinite(v)) throw FormatError(where + "." + key + ": expected a finite number");
  return v;
}

// A whole number in [lo, hi] (TOML integers, or floats with no fraction).
int64_t Whole(const toml::table& t, const char* key, const std::string& where, int64_t fallback, int64_t lo,
              int64_t hi) {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  if (const auto* i = n->as_integer()) {
    const int64_t v = i->get();
    if (v < lo || v > hi) {
      throw FormatError(where + "." + key + ": " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
                        std::to_string(hi) + "]");
    }
    return v;
  }
  const double v = Number(t, key, where, 0.0);
  if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
    throw FormatError(where + "." + key + ": expected a whole number in [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
  }
  return static_cast<int64_t>(v);
}


// `taken_by`: the suite ("FILE: suite") whose `configs` names this file, which
// may not name a third; empty for a suite read on its own.
Suite Parse(const std::string& text, const std::string& path, const std::string& taken_by) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw FormatError(path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  CheckKeys(root, path, {"suite", "config"});
  Suite s;
  s.path = path;
  const toml::table* t = root["suite"].as_table();
  if (!t) throw FormatError(path + ": missing table [suite]");
  const std::string w = path + ": suite";
  CheckKeys(*t, w, {"name", "dataset", "episodes", "limit", "seed", "seeds", "max_steps", "success_distance",
                    "detector_recall", "detector_false_positives", "detector_confusion", "reference", "configs"});
  s.name = String(*t, "name", w, true);
  api::CheckInsidePath(s.name, w + ".name");  // results/<name>
  if (s.name.find('/') != std::string::npos) throw FormatError(w + ".name: '" + s.name + "' holds a '/'; expected one name");
  s.dataset = String(*t, "dataset", w, true);
  if (const std::string e = String(*t, "episodes", w, false); !e.empty()) s.episodes = e;
  api::CheckInsidePath(s.episodes, w + ".episodes");
  s.reference = String(*t, "reference", w, false);
  s.limit = static_cast<int>(Whole(*t, "limit", w, 0, 0, 100000000));
  s.seed = static_cast<uint64_t>(Whole(*t, "seed", w, 0, 0, std::numeric_limits<int64_t>::max()));
  if (const toml::node* seeds = t->get("seeds")) {
    const toml::array* a = seeds->as_array();
    if (!a || a->empty()) throw FormatError(w + ".seeds: expected a list of whole numbers, such as [0, 1, 2]");
    std::set<uint64_t> seen;
    for (size_t i = 0; i < a->size(); ++i) {
      const std::optional<int64_t> v = a->get(i)->value<int64_t>();
      if (!v || *v < 0 || !a->get(i)->is_integer()) {
        throw FormatError(w + ".seeds[" + std::to_string(i) + "]: expected a whole number >= 0");
      }
      if (!seen.insert(static_cast<uint64_t>(*v)).second) {
        throw FormatError(w + ".seeds: " + std::to_string(*v) + " is listed twice");
      }
      s.seeds.push_back(static_cast<uint64_t>(*v));
    }
  }
  s.max_steps = static_cast<int>(Whole(*t, "max_steps", w, 500, 1, 10000000));
  s.success_distance = Number(*t, "success_distance", w, 0.1);
  s.detector.recall = Number(*t, "detector_recall", w, s.detector.recall);
  s.detector.false_positive_rate = Number(*t, "detector_false_positives", w, s.detector.false_positive_rate);
  s.detector.confusion = Number(*t, "detector_confusion", w, s.detector.confusion);
  for (const double v : {s.detector.recall, s.detector.false_positive_rate, s.detector.confusion}) {
    if (v < 0.0 || v > 1.0) throw FormatError(w + ".detector_*: expected a probability in [0, 1]");
  }
  if (s.max_steps <= 0) throw FormatError(w + ".max_steps: expected a positive number");
  if (s.success_distance <= 0) throw FormatError(w + ".success_distance: expected a positive number");
  const std::string configs_from = String(*t, "configs", w, false);
  const toml::array* configs = root["config"].as_array();
  if (!configs_from.empty()) {
    // Another suite's configuration table, for the same rows on other episodes.
    if (!taken_by.empty()) {
      throw FormatError(taken_by + ".configs: '" + path + "' takes its configurations from a third file; name that one");
    }
    if (configs) throw FormatError(w + ".configs: a suite takes its [[config]] rows from another file or has its own, not both");
    const std::string other = (std::filesystem::path(path).parent_path() / configs_from).string();
    if (!std::filesystem::is_regular_file(other)) throw FormatError(w + ".configs: no suite file '" + other + "'");
    s.configs = Parse(api::ReadFile(other), other, w).configs;
  } else if (!configs || configs->empty()) {
    throw FormatError(path + ": no [[config]] rows");
  }
  std::set<std::string> names;
  for (const SuiteConfig& c : s.configs) names.insert(c.name);
  for (size_t i = 0; configs && i < configs->size(); ++i) {
    const std::string cw = path + ": config[" + std::to_string(i) + "]";
    const toml::table* c = configs->get(i)->as_table();
    if (!c) throw FormatError(cw + ": expected a table");
    CheckKeys(*c, cw, {"name", "policy", "params"});
    SuiteConfig sc;
    sc.name = String(*c, "name", cw, true);
    sc.policy = String(*c, "policy", cw, true);
    if (!names.insert(sc.name).second) throw FormatError(cw + ".name: duplicate configuration '" + sc.name + "'");
    const toml::node* params = c->get("params");
    if (params && !params->is_table()) throw FormatError(cw + ".params: expected a table ([config.params])");
    if (const toml::table* p = params ? params->as_table() : nullptr) {
      for (const auto& [key, value] : *p) {
        if (value.is_number()) {
          const double v = value.value<double>().value();
          if (!std::isfinite(v)) throw FormatError(cw + ".params." + std::string(key.str()) + ": expected a finite number");
          sc.params[std::string(key.str())] = v;
        } else if (value.is_string()) {
          sc.params[std::string(key.str())] = value.as_string()->get();
        } else {
          throw FormatError(cw + ".params." + std::string(key.str()) + ": expected a number or a string");
        }
      }
    }
    try {
      agent::PolicyRegistry::Default().Make(sc.policy, sc.params);  // checks name and parameters
    } catch (const Error& e) {
      throw FormatError(cw + ": " + e.what());
    }
    s.configs.push_back(std::move(sc));
  }
  if (!s.reference.empty() && !names.count(s.reference)) {
    throw FormatError(w + ".reference: no configuration named '" + s.reference + "'");
  }
  return s;
}

}  // namespace

Suite ReadSuite(const std::string& path) { return ParseSuite(api::ReadFile(path), path); }

Suite ParseSuite(const std::string& text, const std::string& path) { return Parse(text, path, ""); }

}  // namespace zsn::bench
