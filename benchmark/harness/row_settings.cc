#include "benchmark/harness/row_settings.h"

#include <algorithm>
#include <filesystem>

#include "agent/policies/policy.h"
#include "scenes/layout/file_io.h"
#include "core/error.h"

namespace zsn::bench {
namespace {

namespace fs = std::filesystem;

nlohmann::json Value(const agent::ParamValue& v) {
  if (v.is_text()) return v.text();
  return v.number();
}

void Changes(const nlohmann::json& before, const nlohmann::json& now, const std::string& path,
             std::vector<std::string>& out) {
  if (before.is_object() && now.is_object()) {
    std::vector<std::string> keys;
    for (const auto& [k, v] : before.items()) keys.push_back(k);
    for (const auto& [k, v] : now.items()) {
      if (!before.contains(k)) keys.push_back(k);
    }
    for (const std::string& k : keys) {
      const std::string sub = path.empty() ? k : path + "." + k;
      const nlohmann::json none;
      Changes(before.contains(k) ? before[k] : none, now.contains(k) ? now[k] : none, sub, out);
    }
    return;
  }
  if (before == now) return;
  auto text = [](const nlohmann::json& j) { return j.is_null() ? std::string("(none)") : j.dump(); };
  out.push_back(path + ": " + text(before) + " -> " + text(now));
}

}  // namespace

const char* const kSettingsFile = "configs.json";
const char* const kBuildsKey = "builds";

nlohmann::json RowSettings(const Suite& suite, const SuiteConfig& config, const std::string& dataset_hash,
                           const std::string& episodes_hash) {
  nlohmann::json params = nlohmann::json::object();
  if (const agent::PolicyEntry* entry = agent::PolicyRegistry::Default().Find(config.policy)) {
    for (const agent::ParamSpec& spec : entry->params) params[spec.name] = Value(spec.default_value);
  }
  for (const auto& [k, v] : config.params) params[k] = Value(v);
  nlohmann::json settings = {
      {"policy", config.policy},
      {"params", params},
      {"seed", suite.seed},
      {"seeding", "suite seed ^ fnv1a64(episode id), every configuration alike"},
      // How d0, DTG and success are measured (issue 28): rows of the 8-connected distances are not these.
      {"geodesic", "any-angle (Lazy Theta*) over the navigable 5 cm cells"},
      // The row's columns (issue 29): rows without the target's sightings and failure reasons are not these.
      // (issue 30): rows without the privileged mark and the episode's context are not these.
      {"row_format", "failure reasons, target sightings, privileged, episode context"},
      {"max_steps", MaxSteps(suite, config)},
      {"success_distance", suite.success_distance},
      {"detector", DetectorJson(Detector(suite, config))},
      {"privileged", config.oracles},
      {"dataset", {{"name", suite.dataset}, {"fnv1a64", dataset_hash}}},
      {"episodes", {{"file", suite.episodes}, {"fnv1a64", episodes_hash}}}};
  if (!suite.seeds.empty()) {  // the rows' seeds are the listed ones, not the suite's
    settings["seeds"] = suite.seeds;
    settings["seeding"] = "each listed seed ^ fnv1a64(episode id), the row id '<id>@s<seed>', every configuration alike";
  }
  return settings;
}

std::vector<std::string> SettingsChanges(const nlohmann::json& before, const nlohmann::json& now) {
  auto settings = [](nlohmann::json j) {
    if (j.is_object()) j.erase(kBuildsKey);
    return j;
  };
  std::vector<std::string> out;
  Changes(settings(before), settings(now), "", out);
  return out;
}

std::vector<std::string> RecordedBuilds(const nlohmann::json& record) {
  std::vector<std::string> out;
  if (!record.is_object() || !record.contains(kBuildsKey)) return out;
  const nlohmann::json& b = record.at(kBuildsKey);
  if (!b.is_array()) throw FormatError(std::string(kSettingsFile) + ": '" + kBuildsKey + "' must be a list of revisions");
  for (const nlohmann::json& r : b) {
    if (!r.is_string()) throw FormatError(std::string(kSettingsFile) + ": '" + kBuildsKey + "' must be a list of revisions");
    out.push_back(r.get<std::string>());
  }
  return out;
}

std::vector<std::string> JoinBuilds(std::vector<std::string> a, const std::vector<std::string>& b) {
  for (const std::string& r : b) {
    if (std::find(a.begin(), a.end(), r) == a.end()) a.push_back(r);
  }
  return a;
}

std::map<std::string, nlohmann::json> ReadRecordedSettings(const std::string& dir) {
  std::map<std::string, nlohmann::json> out;
  const std::string path = (fs::path(dir) / kSettingsFile).string();
  if (!fs::exists(path)) return out;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(scenes::ReadFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(path + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw FormatError(path + ": expected an object of configuration name -> settings");
  for (const auto& [name, settings] : j.items()) {
    if (!settings.is_object()) throw FormatError(path + ": " + name + ": expected an object");
    out[name] = settings;
  }
  return out;
}

void WriteRecordedSettings(const std::string& dir, const std::map<std::string, nlohmann::json>& settings) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, s] : settings) j[name] = s;
  scenes::WriteFileAtomic((fs::path(dir) / kSettingsFile).string(), j.dump(1) + "\n");
}

}  // namespace zsn::bench
