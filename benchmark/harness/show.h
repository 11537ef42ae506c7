// `zsonbench show RESULTS EPISODE`: the top-down picture of one row of a
// results folder: the house (rooms, walls, doors, furniture), the target
// category's objects ringed, the trajectory from trajectories.jsonl, start and
// end, and a caption with the row's metrics and stop reason.
#pragma once

#include <string>

namespace zsn::bench {

struct ShowOptions {
  std::string config;     // needed when the folder has several configurations
  std::string out;        // PNG path (default RESULTS/show/<config>__<episode>.png)
  std::string cache_dir;  // where data sets live (default $ZSN_CACHE or .cache/zsonbench)
};

// Returns the PNG path; errors name the folder, the episode and what is missing.
std::string ShowEpisode(const std::string& results_dir, const std::string& episode_id, const ShowOptions& options);

}  // namespace zsn::bench
