#include "sim/env/habitat_episodes.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file_io.h"

namespace zsn::sim {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kSidecar = ".scene.json";

json Position(double x, double y) { return json::array({x, 0.0, -y}); }

json Rotation(double yaw) {
  const double a = yaw - M_PI / 2.0;
  return json::array({0.0, std::sin(a / 2.0), 0.0, std::cos(a / 2.0)});
}

std::string MeshName(const std::string& scene) {
  std::string s = scene;
  if (s.size() > std::string(kSidecar).size() && s.compare(s.size() - std::string(kSidecar).size(), std::string::npos, kSidecar) == 0) {
    s.resize(s.size() - std::string(kSidecar).size());
  }
  return s + ".glb";
}

std::string SidecarName(const std::string& scene_id) {
  std::string s = fs::path(scene_id).filename().string();
  const size_t dot = s.rfind('.');
  if (dot != std::string::npos) s.resize(dot);
  return s + kSidecar;
}

std::string GoalKey(const std::string& mesh, const std::string& category) {
  return fs::path(mesh).filename().string() + "_" + category;
}

}  // namespace

std::string HabitatEpisodesJson(const std::vector<Episode>& episodes, const std::string& scene_prefix) {
  json eps = json::array();
  json goals = json::object();
  std::map<std::string, int> category_ids;
  for (const Episode& e : episodes) {
    const std::string category(api::ObjectCategoryName(e.target));
    category_ids.emplace(category, static_cast<int>(category_ids.size()));
    const std::string mesh = scene_prefix + MeshName(e.scene);
    const std::string key = GoalKey(mesh, category);
    if (!goals.contains(key)) {
      json list = json::array();
      for (const GoalInstance& g : e.goals) {
        json vps = json::array();
        for (const auto& [vx, vy] : g.view_points) {
          vps.push_back({{"agent_state", {{"position", Position(vx, vy)}, {"rotation", json::array({0.0, 0.0, 0.0, 1.0})}}},
                         {"iou", 1.0}});
        }
        list.push_back({{"object_id", g.instance_id},
                        {"object_category", category},
                        {"object_name", category + "_" + std::to_string(g.instance_id)},
                        {"position", Position(g.x, g.y)},
                        {"view_points", vps}});
      }
      goals[key] = list;
    }
    eps.push_back({{"episode_id", e.id},
                   {"scene_id", mesh},
                   {"start_position", Position(e.start.x, e.start.y)},
                   {"start_rotation", Rotation(e.start.yaw)},
                   {"object_category", category},
                   {"goals", json::array()},
                   {"info", {{"geodesic_distance", e.d0}, {"start_room", e.start_room}}}});
  }
  json ids = json::object();
  for (const auto& [c, i] : category_ids) ids[c] = i;
  return json({{"episodes", eps},
               {"goals_by_category", goals},
               {"category_to_task_category_id", ids},
               {"category_to_scene_annotation_category_id", ids}})
      .dump();
}

void WriteHabitatEpisodes(const std::string& path, const std::vector<Episode>& episodes, const std::string& scene_prefix) {
  api::WriteFileAtomic(path, Gzip(HabitatEpisodesJson(episodes, scene_prefix), path));
}

std::vector<Episode> ParseHabitatEpisodes(const std::string& json_text, const std::string& where) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::exception& e) {
    throw FormatError(where + ": not valid JSON: " + e.what());
  }
  if (!root.is_object() || !root.contains("episodes") || !root["episodes"].is_array()) {
    throw FormatError(where + ": expected an object with an 'episodes' array (a Habitat ObjectNav dataset)");
  }
  const json goals = root.value("goals_by_category", json::object());
  if (!goals.is_object()) throw FormatError(where + ": goals_by_category: expected an object");
  std::vector<Episode> out;
  std::set<std::string> ids;
  for (size_t i = 0; i < root["episodes"].size(); ++i) {
    const json& h = root["episodes"][i];
    std::string w = where + ": episodes[" + std::to_string(i) + "]";
    Episode e;
    try {
      const json& id = h.at("episode_id");
      e.id = id.is_string() ? id.get<std::string>() : std::to_string(id.get<int64_t>());
      w += " (" + e.id + ")";
      if (!ids.insert(e.id).second) throw FormatError(w + ": a second episode with this id");
      const std::string scene_id = h.at("scene_id").get<std::string>();
      e.scene = SidecarName(scene_id);
      api::CheckInsidePath(e.scene, w + ": scene_id");
      const auto p = h.at("start_position").get<std::vector<double>>();
      const auto q = h.at("start_rotation").get<std::vector<double>>();
      if (p.size() != 3 || q.size() != 4) throw FormatError(w + ": start_position needs 3 numbers, start_rotation 4");
      if (std::abs(q[0]) > 1e-6 || std::abs(q[2]) > 1e-6) {
        throw FormatError(w + ": start_rotation is not a turn about +y (the robot stands upright)");
      }
      e.start = {p[0], -p[2], std::remainder(2.0 * std::atan2(q[1], q[3]) + M_PI / 2.0, 2.0 * M_PI)};
      for (double v : {e.start.x, e.start.y, e.start.yaw}) {
        if (!std::isfinite(v)) throw FormatError(w + ": a start that is not finite");
      }
      const std::string category = h.at("object_category").get<std::string>();
      const auto c = api::ObjectCategoryFromName(category);
      if (!c) throw FormatError(w + ": object_category: unknown category '" + category + "'");
      e.target = *c;
      if (h.contains("info") && h["info"].is_object()) {
        const json& info = h["info"];
        if (info.contains("geodesic_distance")) e.d0 = info["geodesic_distance"].get<double>();
        if (info.contains("start_room")) e.start_room = info["start_room"].get<std::string>();
      }
      const std::string key = GoalKey(scene_id, category);
      if (!goals.contains(key)) throw FormatError(w + ": goals_by_category has no '" + key + "'");
      for (const json& g : goals[key]) {
        GoalInstance gi;
        gi.instance_id = g.at("object_id").get<int>();
        const auto gp = g.at("position").get<std::vector<double>>();
        if (gp.size() != 3) throw FormatError(w + ": a goal position needs 3 numbers");
        gi.x = gp[0];
        gi.y = -gp[2];
        for (const json& v : g.value("view_points", json::array())) {
          const auto vp = v.at("agent_state").at("position").get<std::vector<double>>();
          if (vp.size() != 3) throw FormatError(w + ": a view point needs 3 numbers");
          gi.view_points.push_back({vp[0], -vp[2]});
        }
        e.goals.push_back(std::move(gi));
      }
    } catch (const json::exception& ex) {
      throw FormatError(w + ": " + ex.what());
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<Episode> ReadHabitatEpisodes(const std::string& path) {
  const std::string bytes = api::ReadFile(path);
  const bool gz = bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f && static_cast<unsigned char>(bytes[1]) == 0x8b;
  return ParseHabitatEpisodes(gz ? Gunzip(bytes, path) : bytes, path);
}

}  // namespace zsn::sim
