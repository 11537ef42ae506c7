// Episode sets in Habitat-Lab's ObjectNav dataset format (the gzipped JSON of
// habitat-lab's ObjectNavDatasetV1: `episodes[]` with episode_id, scene_id,
// start_position, start_rotation, object_category, info.geodesic_distance,
// and `goals_by_category` "<scene file>_<category>" -> the goal objects with
// their view points), so episode sets move between zsonbench and Habitat.
//
// Coordinates (docs/habitat.md): Habitat is y-up with the agent facing -z at
// zero rotation; zsonbench's plan frame is z-up (x east, y north, yaw
// counter-clockwise from +x), and its scene meshes are written to glTF as
// (x, z, -y). So a plan point (x, y) is Habitat's [x, 0, -y] (the floor at
// height 0) and a yaw is a rotation of yaw - pi/2 about +y, as the quaternion
// [0, sin(a/2), 0, cos(a/2)] ([x, y, z, w], habitat-lab's order). Scenes are
// named by their mesh (`X.glb`) in Habitat and by their sidecar
// (`X.scene.json`) here.
#pragma once

#include <string>
#include <vector>

#include "sim/env/episode.h"

namespace zsn::sim {

// The Habitat dataset's JSON text for `episodes`. `scene_prefix` is put before
// each scene's mesh name in scene_id (habitat-lab joins scene_id to its
// scenes_dir; "" keeps the bare name).
std::string HabitatEpisodesJson(const std::vector<Episode>& episodes, const std::string& scene_prefix = "");
// Written gzipped (habitat-lab reads .json.gz), atomically.
void WriteHabitatEpisodes(const std::string& path, const std::vector<Episode>& episodes,
                          const std::string& scene_prefix = "");

// Back: each episode's goals are its category's goals_by_category entry; the
// scene is the mesh's base name as a sidecar (the folder and `scene_prefix`
// dropped); start_room comes from info.start_room when present. Unknown
// categories, missing keys, a rotation that is not about +y, and a goal key
// with no entry are errors naming the episode.
std::vector<Episode> ParseHabitatEpisodes(const std::string& json_text, const std::string& where);
// From a file, gzipped (.json.gz) or not.
std::vector<Episode> ReadHabitatEpisodes(const std::string& path);

}  // namespace zsn::sim
