// ObjectNav episodes in the spirit of Habitat's format, one JSON object a line,
// gzipped: id, scene, start pose, target category, goal instances with their
// view points, the start geodesic d0 and the start room.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/taxonomy.h"
#include "sim/api/types.h"

namespace zsn::sim {

class SceneModel;

struct GoalInstance {
  int instance_id = 0;
  double x = 0.0, y = 0.0;                       // the object's centre
  std::vector<std::pair<double, double>> view_points;
};

struct Episode {
  std::string id;
  std::string scene;  // the scene file, relative to the episode file's data set folder
  api::Pose start;
  api::ObjectCategory target = api::ObjectCategory::kChair;
  std::vector<GoalInstance> goals;
  double d0 = 0.0;    // geodesic from the start to the nearest view point
  std::string start_room;
};

std::string EpisodeToJsonLine(const Episode& e);
Episode EpisodeFromJsonLine(const std::string& line, const std::string& where);

// Gzipped JSON lines, written atomically; reading names the file and line.
void WriteEpisodes(const std::string& path, const std::vector<Episode>& episodes);
std::vector<Episode> ReadEpisodes(const std::string& path);
// The same from a file's bytes (`where` names it in errors). The text is
// decompressed up to `max_text` bytes: beyond is an error (a gzip bomb, or not
// an episode file), as is a file that is not gzip or is cut short.
constexpr size_t kMaxEpisodeText = size_t{256} << 20;  // 256 MiB: a million episodes
std::vector<Episode> ParseEpisodes(const std::string& gz_bytes, const std::string& where,
                                   size_t max_text = kMaxEpisodeText);
// gzip with a fixed header (the same text, the same bytes), and back with the
// limit and errors of ParseEpisodes.
std::string Gzip(const std::string& text, const std::string& where);
std::string Gunzip(const std::string& gz_bytes, const std::string& where, size_t max_text = kMaxEpisodeText);

struct EpisodeSpec {
  std::vector<api::ObjectCategory> targets;  // default: HM3D-6
  double min_d0 = 1.0;
  double max_d0 = 1e9;
  int per_scene = 10;
  uint64_t seed = 0;
};

// Episodes in one scene: the target uniform among the categories present (with
// view points) that have a start with d0 in range, the start uniform over the
// cells of the main navigable region with d0 in range, the heading uniform.
// The same seed gives the same episodes; a scene with no feasible target gives
// none.
std::vector<Episode> MakeEpisodes(const SceneModel& scene, const std::string& scene_ref, const EpisodeSpec& spec);

}  // namespace zsn::sim
