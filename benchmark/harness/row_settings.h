// What determines the rows of one configuration of a suite, and the record of
// it in a results folder, so that a resumed run never keeps rows made under
// other settings.
//
// A configuration's settings: its policy with every declared parameter (the
// defaults filled in), the suite's seed (its seeds, when it lists some),
// the geodesic that measures d0 and success, max_steps, success_distance,
// the detector and the oracles (privileged), the data set (its name and the content hash of its dataset.json)
// and the episode file (name and FNV-1a 64 of its bytes). Not its name (rows
// are keyed by it), not the suite's limit (it only picks episodes), not the
// code revision (run.json records that).
//
// `configs.json` in a results folder records, per configuration name, the
// settings its rows were made under. `zsonbench run` compares them with the
// suite's before it resumes: a configuration with rows whose settings changed
// stops the run with what changed, unless --force, which drops those rows and
// runs them again.
//
// Beside the settings, a configuration's record lists the builds (git
// revisions, build_info.h) whose rows it has (`builds`): the revision is not
// a setting, so a resumed run keeps rows made by an older build, and says so
// (RunReport::warnings) when one configuration's rows come from more than one.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "benchmark/harness/suite.h"

namespace zsn::bench {

extern const char* const kSettingsFile;  // "configs.json"
extern const char* const kBuildsKey;     // "builds": in a configuration's record, not a setting

// The settings of `config` (see above). `dataset_hash` and `episodes_hash` are
// the content hashes of the data set and the episode file.
nlohmann::json RowSettings(const Suite& suite, const SuiteConfig& config, const std::string& dataset_hash,
                           const std::string& episodes_hash);

// What differs between two settings, one line per leaf: "max_steps: 500 -> 400",
// "params.turn_penalty: 0.3 -> 0.45", "params.x: (none) -> 2"; empty when equal.
// A record's `builds` is no setting and not compared.
std::vector<std::string> SettingsChanges(const nlohmann::json& before, const nlohmann::json& now);

// configs.json of `dir`: name -> settings; empty when the file is absent. A
// file that does not parse is a FormatError naming it.
std::map<std::string, nlohmann::json> ReadRecordedSettings(const std::string& dir);
void WriteRecordedSettings(const std::string& dir, const std::map<std::string, nlohmann::json>& settings);

// The builds a record lists (empty when it lists none: a folder from before
// they were recorded); and `a`'s followed by those of `b` not in it.
std::vector<std::string> RecordedBuilds(const nlohmann::json& record);
std::vector<std::string> JoinBuilds(std::vector<std::string> a, const std::vector<std::string>& b);

}  // namespace zsn::bench
