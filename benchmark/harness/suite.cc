#include "benchmark/harness/suite.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <algorithm>
#include <cstdio>

#include <toml++/toml.h>

#include "agent/policies/policy.h"
#include "benchmark/harness/oracles.h"
#include "core/error.h"
#include "core/file_io.h"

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


const char* const kDetectorNumbers[] = {"detector_recall", "detector_false_positives", "detector_confusion"};

struct DetectorChoice {
  std::string preset;
  std::map<std::string, double> numbers;
};

std::string PresetList() {
  std::string out;
  for (const std::string& n : sim::DetectorPresetNames()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

void CheckPreset(const std::string& name, const std::string& where) {
  if (!sim::DetectorPreset(name)) throw FormatError(where + ": unknown detector preset '" + name + "' (known: " + PresetList() + ")");
}

void CheckProbability(double v, const std::string& where) {
  if (v < 0.0 || v > 1.0) throw FormatError(where + ": expected a probability in [0, 1]");
}

// `detector` (a preset) and the detector_* numbers of a table.
DetectorChoice ReadDetector(const toml::table& t, const std::string& where) {
  DetectorChoice d;
  d.preset = String(t, "detector", where, false);
  if (!d.preset.empty()) CheckPreset(d.preset, where + ".detector");
  for (const char* k : kDetectorNumbers) {
    if (!t.get(k)) continue;
    d.numbers[k] = Number(t, k, where, 0.0);
    CheckProbability(d.numbers[k], where + "." + k);
  }
  return d;
}

void ApplyDetectorNumbers(sim::InstanceDetectorConfig& d, const std::map<std::string, double>& numbers) {
  for (const auto& [k, v] : numbers) {
    if (k == "detector_recall") d.recall = v;
    if (k == "detector_false_positives") d.false_positive_rate = v;
    if (k == "detector_confusion") d.confusion = v;
  }
}

// A TOML value as a sweep writes it: numbers shortest ("0.1", "500"), texts as they are.
std::string ValueText(const toml::node& n, const std::string& where) {
  if (n.is_string()) return n.as_string()->get();
  if (n.is_integer()) return std::to_string(n.as_integer()->get());
  if (n.is_floating_point()) {
    const double v = n.as_floating_point()->get();
    if (!std::isfinite(v)) throw FormatError(where + ": expected a finite number");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
  }
  throw FormatError(where + ": expected a number or a string");
}

// The config rows of a [[config]] table entry (after name, policy, params).
void ReadConfigSettings(const toml::table& c, const std::string& cw, SuiteConfig& sc) {
  if (c.get("max_steps")) sc.max_steps = static_cast<int>(Whole(c, "max_steps", cw, 500, 1, 10000000));
  const DetectorChoice d = ReadDetector(c, cw);
  sc.detector_preset = d.preset;
  sc.detector_numbers = d.numbers;
  if (const toml::node* o = c.get("oracle")) {
    if (o->is_string()) {
      sc.oracles.push_back(o->as_string()->get());
    } else if (const toml::array* a = o->as_array()) {
      for (size_t i = 0; i < a->size(); ++i) {
        if (!a->get(i)->is_string()) throw FormatError(cw + ".oracle[" + std::to_string(i) + "]: expected a name");
        sc.oracles.push_back(a->get(i)->as_string()->get());
      }
    } else {
      throw FormatError(cw + ".oracle: expected a name or a list of names");
    }
  }
  if (sc.detector_preset == "ideal") sc.oracles.push_back("detector");
  std::sort(sc.oracles.begin(), sc.oracles.end());
  sc.oracles.erase(std::unique(sc.oracles.begin(), sc.oracles.end()), sc.oracles.end());
  CheckOracles(sc.oracles, cw + ".oracle");
  const bool ideal = std::count(sc.oracles.begin(), sc.oracles.end(), "detector") > 0;
  if (ideal && (!sc.detector_numbers.empty() || (!sc.detector_preset.empty() && sc.detector_preset != "ideal"))) {
    throw FormatError(cw + ": the detector oracle is the ideal detector; it takes no other detector settings");
  }
  if (ideal) sc.detector_preset = "ideal";
  sc.bounds = String(c, "bounds", cw, false);
  if (!sc.bounds.empty() && !sc.privileged()) throw FormatError(cw + ".bounds: only a privileged configuration (with an oracle) bounds another");
}

// Checks a configuration's policy, parameters and oracles by making it.
void CheckConfig(const SuiteConfig& sc, const std::string& cw) {
  std::unique_ptr<agent::Policy> policy;
  try {
    policy = agent::PolicyRegistry::Default().Make(sc.policy, sc.params);  // checks name and parameters
  } catch (const Error& e) {
    throw FormatError(cw + ": " + e.what());
  }
  for (const std::string& o : sc.oracles) {
    if (!FindOracle(o)->rooms) continue;
    agent::Privileged p;
    p.rooms = agent::Privileged::Rooms::kAll;
    p.room_at = [](const Eigen::Vector2d&) { return -1; };
    if (!policy->Grant(p)) {
      throw FormatError(cw + ".oracle: policy '" + sc.policy + "' keeps no room map to give '" + o +
                        "' to (an EAM policy does: eam-mhr, eam-frontier)");
    }
  }
}

bool IsDetectorNumber(const std::string& param) {
  return std::find(std::begin(kDetectorNumbers), std::end(kDetectorNumbers), param) != std::end(kDetectorNumbers);
}

// The swept configuration of `base` at a value (named CONFIG@PARAM=VALUE), or
// nullopt when the value is the one `base` has already (its point is `base`).
std::optional<SuiteConfig> SweptConfig(const Suite& s, const SuiteConfig& base, const std::string& param,
                                       const std::string& value, const toml::node& node, const std::string& vw) {
  SuiteConfig c = base;
  c.name = base.name + "@" + param + "=" + value;
  c.swept_from = base.name;
  c.bounds.clear();  // a swept upper bound bounds the same point of what its base bounds (BoundOf)
  const bool ideal = std::count(base.oracles.begin(), base.oracles.end(), "detector") > 0;
  if (param == "max_steps") {
    toml::table one;
    one.insert("max_steps", node);
    c.max_steps = static_cast<int>(Whole(one, "max_steps", vw, 500, 1, 10000000));
    if (*c.max_steps == MaxSteps(s, base)) return std::nullopt;
  } else if (param == "detector") {
    if (Detector(s, base) == *sim::DetectorPreset(value)) return std::nullopt;
    c.detector_preset = value;
    c.detector_numbers.clear();
    c.oracles.erase(std::remove(c.oracles.begin(), c.oracles.end(), "detector"), c.oracles.end());
    if (value == "ideal") c.oracles.push_back("detector");
    std::sort(c.oracles.begin(), c.oracles.end());
  } else if (IsDetectorNumber(param)) {
    if (ideal) throw FormatError(vw + ": " + base.name + " has the ideal detector; its settings cannot be swept");
    if (!node.is_number()) throw FormatError(vw + ": expected a number");
    const double v = node.value<double>().value();
    CheckProbability(v, vw);
    const sim::InstanceDetectorConfig before = Detector(s, base);
    c.detector_numbers[param] = v;
    if (Detector(s, c) == before) return std::nullopt;
  } else {
    agent::ParamValue v;
    if (node.is_string()) {
      v = node.as_string()->get();
    } else if (node.is_number()) {
      v = node.value<double>().value();
    } else {
      throw FormatError(vw + ": expected a number or a string");
    }
    agent::ParamValue now;
    if (auto it = base.params.find(param); it != base.params.end()) {
      now = it->second;
    } else {
      for (const agent::ParamSpec& p : agent::PolicyRegistry::Default().Find(base.policy)->params) {
        if (p.name == param) now = p.default_value;
      }
    }
    if (v == now) return std::nullopt;
    c.params[param] = v;
  }
  return c;
}

// A sweep's parameter must be a setting the harness knows or a parameter of the swept policy.
void CheckSweepParam(const std::string& param, const SuiteConfig& base, const std::string& sw) {
  if (param == "house_rooms" || param == "max_steps" || param == "detector" || IsDetectorNumber(param)) return;
  for (const agent::ParamSpec& p : agent::PolicyRegistry::Default().Find(base.policy)->params) {
    if (p.name == param) return;
  }
  throw FormatError(sw + ".param: '" + param + "' is no parameter of policy '" + base.policy + "' (of " + base.name +
                    "), nor max_steps, detector, detector_recall, detector_false_positives, detector_confusion or "
                    "house_rooms");
}

// The configurations a sweep names (default: every unprivileged one of the table).
std::vector<std::string> SweepBases(const toml::table& t, const Suite& s, size_t table_configs, const std::string& sw) {
  std::vector<std::string> out;
  const toml::node* bases = t.get("configs");
  if (!bases) {
    for (size_t c = 0; c < table_configs; ++c) {
      if (!s.configs[c].privileged()) out.push_back(s.configs[c].name);
    }
    return out;
  }
  const toml::array* a = bases->as_array();
  if (!a || a->empty()) throw FormatError(sw + ".configs: expected a list of configuration names");
  for (size_t k = 0; k < a->size(); ++k) {
    if (!a->get(k)->is_string()) throw FormatError(sw + ".configs[" + std::to_string(k) + "]: expected a name");
    const std::string b = a->get(k)->as_string()->get();
    bool found = false;
    for (size_t c = 0; c < table_configs; ++c) found = found || s.configs[c].name == b;
    if (!found) throw FormatError(sw + ".configs: no configuration named '" + b + "' in the table");
    out.push_back(b);
  }
  return out;
}

// Expands the [[sweep]] tables of `path` over the first `table_configs`
// configurations of `s` (the table's own), against `s`'s settings.
void ReadSweeps(const toml::array& sweeps, const std::string& path, Suite& s) {
  const size_t table_configs = s.configs.size();
  std::set<std::string> names;
  for (const SuiteConfig& c : s.configs) names.insert(c.name);
  for (size_t i = 0; i < sweeps.size(); ++i) {
    const std::string sw = path + ": sweep[" + std::to_string(i) + "]";
    const toml::table* t = sweeps.get(i)->as_table();
    if (!t) throw FormatError(sw + ": expected a table");
    CheckKeys(*t, sw, {"param", "values", "configs"});
    Sweep sweep;
    sweep.param = String(*t, "param", sw, true);
    sweep.houses = sweep.param == "house_rooms";
    const toml::array* values = t->get("values") ? t->get("values")->as_array() : nullptr;
    if (!values || values->empty()) throw FormatError(sw + ".values: expected a list of values");
    for (size_t k = 0; k < values->size(); ++k) {
      const std::string vw = sw + ".values[" + std::to_string(k) + "]";
      const std::string v = ValueText(*values->get(k), vw);
      if (std::count(sweep.values.begin(), sweep.values.end(), v)) throw FormatError(vw + ": '" + v + "' is listed twice");
      if (sweep.houses) {
        try {
          HouseRoomsMatch(v, 0);  // checks the form
        } catch (const FormatError& e) {
          throw FormatError(vw + ": " + e.what());
        }
      }
      if (sweep.param == "detector") CheckPreset(v, vw);
      sweep.values.push_back(v);
    }
    sweep.bases = SweepBases(*t, s, table_configs, sw);
    for (const std::string& b : sweep.bases) {
      const SuiteConfig base = *std::find_if(s.configs.begin(), s.configs.begin() + static_cast<long>(table_configs),
                                             [&](const SuiteConfig& c) { return c.name == b; });
      CheckSweepParam(sweep.param, base, sw);
      for (size_t k = 0; k < sweep.values.size(); ++k) {
        const std::string& v = sweep.values[k];
        const std::string vw = sw + ".values[" + std::to_string(k) + "]";
        const std::optional<SuiteConfig> c =
            sweep.houses ? std::nullopt : SweptConfig(s, base, sweep.param, v, *values->get(k), vw);
        if (!c) {
          sweep.points.push_back({b, v, b});
          continue;
        }
        if (!names.insert(c->name).second) throw FormatError(sw + ": configuration '" + c->name + "' is made twice");
        CheckConfig(*c, sw + " (" + c->name + ")");
        sweep.points.push_back({b, v, c->name});
        s.configs.push_back(*c);
      }
    }
    s.sweeps.push_back(std::move(sweep));
  }
}

// The [[sweep]] tables of a suite file (null when none).
const toml::array* SweepTables(const toml::table& root, const std::string& path) {
  const toml::node* sweeps = root.get("sweep");
  if (!sweeps) return nullptr;
  const toml::array* a = sweeps->as_array();
  if (!a) throw FormatError(path + ": sweep: expected [[sweep]] tables");
  return a;
}

// The [suite] table's `seeds` into `s` (none: `s.seeds` stays empty).
void ReadSeeds(const toml::table& t, const std::string& w, Suite& s) {
  if (const toml::node* seeds = t.get("seeds")) {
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
}

// The [suite] table's settings into `s` (all but `configs`), checked.
void ReadSuiteSettings(const toml::table& t, const std::string& w, Suite& s) {
  CheckKeys(t, w, {"name", "dataset", "episodes", "limit", "seed", "seeds", "max_steps", "success_distance",
                   "detector", "detector_recall", "detector_false_positives", "detector_confusion", "reference",
                   "configs"});
  s.name = String(t, "name", w, true);
  api::CheckInsidePath(s.name, w + ".name");  // results/<name>
  if (s.name.find('/') != std::string::npos) throw FormatError(w + ".name: '" + s.name + "' holds a '/'; expected one name");
  s.dataset = String(t, "dataset", w, true);
  if (const std::string e = String(t, "episodes", w, false); !e.empty()) s.episodes = e;
  api::CheckInsidePath(s.episodes, w + ".episodes");
  s.reference = String(t, "reference", w, false);
  s.limit = static_cast<int>(Whole(t, "limit", w, 0, 0, 100000000));
  s.seed = static_cast<uint64_t>(Whole(t, "seed", w, 0, 0, std::numeric_limits<int64_t>::max()));
  ReadSeeds(t, w, s);
  s.max_steps = static_cast<int>(Whole(t, "max_steps", w, 500, 1, 10000000));
  s.success_distance = Number(t, "success_distance", w, 0.1);
  {
    const DetectorChoice d = ReadDetector(t, w);
    if (!d.preset.empty()) s.detector = *sim::DetectorPreset(d.preset);
    ApplyDetectorNumbers(s.detector, d.numbers);
    if (s.detector.ideal) {
      throw FormatError(w + ".detector: the ideal detector is privileged: give it to a configuration (oracle = \"detector\")");
    }
  }
  if (s.max_steps <= 0) throw FormatError(w + ".max_steps: expected a positive number");
  if (s.success_distance <= 0) throw FormatError(w + ".success_distance: expected a positive number");
}

// A [[config]] row's [config.params] into `sc`: numbers (finite) and strings.
void ReadConfigParams(const toml::table& c, const std::string& cw, SuiteConfig& sc) {
  const toml::node* params = c.get("params");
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
}

// The [[config]] rows of `path` (null: none), checked, after those already in
// `s`; `names` holds the names taken and gains each row's.
void ReadConfigRows(const toml::array* configs, const std::string& path, std::set<std::string>& names, Suite& s) {
  for (size_t i = 0; configs && i < configs->size(); ++i) {
    const std::string cw = path + ": config[" + std::to_string(i) + "]";
    const toml::table* c = configs->get(i)->as_table();
    if (!c) throw FormatError(cw + ": expected a table");
    CheckKeys(*c, cw, {"name", "policy", "params", "max_steps", "detector", "detector_recall", "detector_false_positives",
                       "detector_confusion", "oracle", "bounds"});
    SuiteConfig sc;
    sc.name = String(*c, "name", cw, true);
    sc.policy = String(*c, "policy", cw, true);
    if (!names.insert(sc.name).second) throw FormatError(cw + ".name: duplicate configuration '" + sc.name + "'");
    ReadConfigParams(*c, cw, sc);
    ReadConfigSettings(*c, cw, sc);
    CheckConfig(sc, cw);
    s.configs.push_back(std::move(sc));
  }
}

// Every `bounds` of the suite names one of its configurations, an unprivileged one.
void CheckBounds(const Suite& s, const std::string& path) {
  for (const SuiteConfig& c : s.configs) {
    if (c.bounds.empty()) continue;
    const auto b = std::find_if(s.configs.begin(), s.configs.end(), [&](const SuiteConfig& x) { return x.name == c.bounds; });
    if (b == s.configs.end()) throw FormatError(path + ": config '" + c.name + "'.bounds: no configuration named '" + c.bounds + "'");
    if (b->privileged()) {
      throw FormatError(path + ": config '" + c.name + "'.bounds: '" + c.bounds + "' is privileged; an upper bound bounds an agent");
    }
  }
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
  CheckKeys(root, path, {"suite", "config", "sweep"});
  Suite s;
  s.path = path;
  const toml::table* t = root["suite"].as_table();
  if (!t) throw FormatError(path + ": missing table [suite]");
  const std::string w = path + ": suite";
  ReadSuiteSettings(*t, w, s);
  const std::string configs_from = String(*t, "configs", w, false);
  const toml::array* configs = root["config"].as_array();
  toml::table taken_root;  // the file configs_from names, parsed
  std::string taken_path;
  if (!configs_from.empty()) {
    // Another suite's configuration table, for the same rows on other episodes.
    if (!taken_by.empty()) {
      throw FormatError(taken_by + ".configs: '" + path + "' takes its configurations from a third file; name that one");
    }
    if (configs) throw FormatError(w + ".configs: a suite takes its [[config]] rows from another file or has its own, not both");
    const std::string other = (std::filesystem::path(path).parent_path() / configs_from).string();
    if (!std::filesystem::is_regular_file(other)) throw FormatError(w + ".configs: no suite file '" + other + "'");
    // Its table's own rows; its sweeps are expanded below against this suite's settings.
    for (SuiteConfig& c : Parse(api::ReadFile(other), other, w).configs) {
      if (c.swept_from.empty()) s.configs.push_back(std::move(c));
    }
    taken_root = toml::parse(api::ReadFile(other), other);
    taken_path = other;
  } else if (!configs || configs->empty()) {
    throw FormatError(path + ": no [[config]] rows");
  }
  std::set<std::string> names;
  for (const SuiteConfig& c : s.configs) names.insert(c.name);
  ReadConfigRows(configs, path, names, s);
  const toml::array* own = SweepTables(root, path);
  const toml::array* taken = taken_path.empty() ? nullptr : SweepTables(taken_root, taken_path);
  if (own && taken) throw FormatError(path + ": [[sweep]]: '" + configs_from + "' has sweeps of its own; sweep in one file");
  if (own) ReadSweeps(*own, path, s);
  if (taken) ReadSweeps(*taken, taken_path, s);
  CheckBounds(s, path);
  if (!s.reference.empty() && !names.count(s.reference)) {
    throw FormatError(w + ".reference: no configuration named '" + s.reference + "'");
  }
  return s;
}

}  // namespace

int MaxSteps(const Suite& suite, const SuiteConfig& config) { return config.max_steps.value_or(suite.max_steps); }

sim::InstanceDetectorConfig Detector(const Suite& suite, const SuiteConfig& config) {
  sim::InstanceDetectorConfig d = suite.detector;
  if (!config.detector_preset.empty()) d = *sim::DetectorPreset(config.detector_preset);
  ApplyDetectorNumbers(d, config.detector_numbers);
  return d;
}

nlohmann::json DetectorJson(const sim::InstanceDetectorConfig& d) {
  if (d.ideal) return {{"ideal", true}};
  return {{"recall", d.recall},           {"min_pixels", d.min_pixels},
          {"full_recall_range", d.full_recall_range}, {"max_range", d.max_range},
          {"far_recall", d.far_recall},   {"false_positives", d.false_positive_rate},
          {"confusion", d.confusion}};
}

sim::InstanceDetectorConfig DetectorFromJson(const nlohmann::json& j) {
  if (j.value("ideal", false)) return *sim::DetectorPreset("ideal");
  sim::InstanceDetectorConfig d;
  d.recall = j.value("recall", d.recall);
  d.min_pixels = j.value("min_pixels", d.min_pixels);
  d.full_recall_range = j.value("full_recall_range", d.full_recall_range);
  d.max_range = j.value("max_range", d.max_range);
  d.far_recall = j.value("far_recall", d.far_recall);
  d.false_positive_rate = j.value("false_positives", d.false_positive_rate);
  d.confusion = j.value("confusion", d.confusion);
  return d;
}

std::string BoundOf(const Suite& suite, const SuiteConfig& config) {
  if (!config.privileged()) return "";
  if (!config.bounds.empty()) return config.bounds;
  if (!config.swept_from.empty()) {
    // A swept upper bound: the same point of the same sweep of what its base bounds.
    for (const Sweep& w : suite.sweeps) {
      for (const SweepPoint& p : w.points) {
        if (p.config != config.name) continue;
        for (const SuiteConfig& base : suite.configs) {
          if (base.name != p.base) continue;
          const std::string bound = BoundOf(suite, base);
          for (const SweepPoint& q : w.points) {
            if (q.base == bound && q.value == p.value) return q.config;
          }
        }
      }
    }
    return "";
  }
  // The same policy, parameters and budget; the same detector unless that is the oracle.
  const bool detector = std::count(config.oracles.begin(), config.oracles.end(), "detector") > 0;
  for (const SuiteConfig& c : suite.configs) {
    if (c.privileged() || c.policy != config.policy || c.params != config.params) continue;
    if (MaxSteps(suite, c) != MaxSteps(suite, config)) continue;
    if (!detector && !(Detector(suite, c) == Detector(suite, config))) continue;
    return c.name;
  }
  return "";
}

bool HouseRoomsMatch(const std::string& value, int rooms) {
  // "A-B", "A-" or "N"
  const size_t dash = value.find('-');
  auto whole = [&](const std::string& t) {
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 6) {
      throw FormatError("house_rooms value '" + value + "': expected N, A-B or A- (numbers of rooms)");
    }
    return std::stoi(t);
  };
  if (dash == std::string::npos) return rooms == whole(value);
  const int lo = whole(value.substr(0, dash));
  const std::string rest = value.substr(dash + 1);
  const int hi = rest.empty() ? 1000000 : whole(rest);
  if (hi < lo) throw FormatError("house_rooms value '" + value + "': the range is empty");
  return rooms >= lo && rooms <= hi;
}

Suite ReadSuite(const std::string& path) { return ParseSuite(api::ReadFile(path), path); }

Suite ParseSuite(const std::string& text, const std::string& path) { return Parse(text, path, ""); }

}  // namespace zsn::bench
