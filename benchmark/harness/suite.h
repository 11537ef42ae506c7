// A benchmark suite (TOML): which episodes, the limits, the seed, and a table of
// configurations, one row per configuration and one column per flag (the policy
// and its parameters). Unknown keys are errors naming the file and key.
//
//   [suite]   name, dataset (a data set name in the cache or a folder),
//             episodes (file in the data set folder, default episodes.jsonl.gz),
//             limit (0 = all), seed, seeds (a list: every episode runs once
//             under each, its rows' ids "<id>@s<seed>"; summaries pool the
//             seeds of a house), max_steps (500), success_distance (0.1),
//             detector_recall (0.95), detector_false_positives (0.02),
//             detector_confusion (0.05): the simulated semantic sensor,
//             reference (the configuration paired.csv compares the others
//             with; default the first), configs (another suite file, relative
//             to this one's folder, whose [[config]] rows this suite runs:
//             the same configurations on other episodes)
//   [[config]] name, policy, and [config.params] NAME = number or "text"
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "agent/policies/policy.h"
#include "sim/perception/instance_detector.h"

namespace zsn::bench {

struct SuiteConfig {
  std::string name;
  std::string policy;
  agent::Params params;
};

struct Suite {
  std::string path;
  std::string name;
  std::string dataset;
  std::string episodes = "episodes.jsonl.gz";
  int limit = 0;
  uint64_t seed = 0;
  std::vector<uint64_t> seeds;  // empty: each episode once, under `seed`
  int max_steps = 500;
  double success_distance = 0.1;
  sim::InstanceDetectorConfig detector;
  std::string reference;  // a configuration's name; empty: the first
  std::vector<SuiteConfig> configs;
};

// Parses and checks the suite: unknown keys, unknown policies and their
// parameters are errors before any work starts.
Suite ReadSuite(const std::string& path);
// The same from a file's text (`path` names it in errors).
Suite ParseSuite(const std::string& text, const std::string& path);

}  // namespace zsn::bench
