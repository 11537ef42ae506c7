// `zsonbench show RESULTS EPISODE`: the top-down picture of one row of a
// results folder: the house (rooms, walls, doors, furniture), the target
// category's objects ringed, the trajectory from trajectories.jsonl, start and
// end, the target's first detection, first true detection and the agent's
// first belief marked on it, and a caption with the row's metrics, stop
// reason and failure reason.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "scenes/layout/layout.h"

namespace zsn::bench {

struct ShowOptions {
  std::string config;     // needed when the folder has several configurations
  std::string out;        // PNG path (default RESULTS/show/<config>__<episode>.png)
  std::string cache_dir;  // where data sets live (default $ZSN_CACHE or .cache/zsonbench)
  int eam_step = -1;      // >= 0: also draw the policy's room map at this step (the episode is replayed)
  bool video = false;     // also write an MP4 (<out without .png>.mp4): the first-person view beside the map
  double fps = 10.0;      // frames (steps) a second of the video
};

// With eam_step: the episode is replayed (same policy, parameters, seed and
// sensor noise as the row, so the same steps) up to that step (or its end),
// and a second PNG (<out>__eam<step>.png) shows the ground-truth room types,
// the EAM's observed room types and the EAM with its predictions, side by
// side on the agent's cells, with the path so far. Its path is returned in
// `eam_png` when given.

// With video: one frame per pose of the trajectory, the first-person RGB
// rendered at that pose (the sensor of the run, scaled up) beside the
// top-down map with the path so far and the robot's heading, as Habitat's
// top-down map videos; H.264-free MP4 ('mp4v', OpenCV's FFmpeg writer),
// written to a temporary name and renamed. Its path goes to `video_path`.

// Returns the PNG path; errors name the folder, the episode and what is missing.
std::string ShowEpisode(const std::string& results_dir, const std::string& episode_id, const ShowOptions& options,
                        std::string* eam_png = nullptr, std::string* video_path = nullptr);

// `s` with every character but letters, digits, '-', '_' and '.' made '_'
// (configuration names and episode ids in file names).
std::string SafeName(const std::string& s);

// The top-down picture of one row (`row`: its episodes.csv fields) on its
// house: rooms, walls, doors, furniture, the target category's objects
// ringed, the path through `poses` (plan x, y), start and end, and the caption
// band. `bare_map`, when given, gets the picture before the path is drawn.
// `marks` are drawn on the path at their steps, labelled.
struct TrajectoryMark {
  int step = 0;
  std::string label;
};
// The row's columns are read by name from `header` (episodes.csv's): a
// missing one is a FormatError naming it.
cv::Mat TrajectoryPicture(const scenes::Layout& layout, const std::vector<std::string>& header,
                          const std::vector<std::string>& row, const std::vector<cv::Point2d>& poses,
                          cv::Mat* bare_map = nullptr, const std::vector<TrajectoryMark>& marks = {});

// The points of a row worth marking, from its columns by name (none for rows
// of older builds): the first detection of the target ("seen"), the first
// true one ("true"), the agent's first belief ("believed").
std::vector<TrajectoryMark> SightingMarks(const std::vector<std::string>& header, const std::vector<std::string>& row);

}  // namespace zsn::bench
