#include "benchmark/harness/oracles.h"

#include <algorithm>
#include <deque>
#include <map>
#include <set>

#include "core/error.h"

namespace zsn::bench {

const std::vector<OracleInfo>& Oracles() {
  static const std::vector<OracleInfo> list = {
      {"rooms", "the EAM's room-type layer is the ground truth on every cell, seen or not", true},
      {"seen-rooms", "the EAM's room-type layer is the ground truth on the observed cells, nothing predicted", true},
      {"unseen-rooms", "the EAM's room-type layer is the ground truth on the cells not observed (a perfect inpainter), "
                       "the agent's own on the observed ones", true},
      {"detector", "the ideal detector: every instance in view, its true category and mask, score 1", false},
  };
  return list;
}

const OracleInfo* FindOracle(const std::string& name) {
  for (const OracleInfo& o : Oracles()) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

std::string OracleText(const std::vector<std::string>& oracles) {
  std::string out;
  for (const std::string& o : oracles) out += (out.empty() ? "" : "+") + o;
  return out;
}

void CheckOracles(const std::vector<std::string>& oracles, const std::string& where) {
  int rooms = 0;
  for (const std::string& o : oracles) {
    const OracleInfo* info = FindOracle(o);
    if (!info) {
      std::string known;
      for (const OracleInfo& k : Oracles()) known += (known.empty() ? "" : ", ") + k.name;
      throw FormatError(where + ": unknown oracle '" + o + "' (known: " + known + ")");
    }
    rooms += info->rooms;
  }
  if (rooms > 1) throw FormatError(where + ": rooms, seen-rooms and unseen-rooms exclude each other; name one");
}

agent::Privileged PrivilegedTruth(const std::vector<std::string>& oracles, const sim::SceneModel& scene) {
  agent::Privileged p;
  for (const std::string& o : oracles) {
    if (o == "rooms") p.rooms = agent::Privileged::Rooms::kAll;
    if (o == "seen-rooms") p.rooms = agent::Privileged::Rooms::kSeen;
    if (o == "unseen-rooms") p.rooms = agent::Privileged::Rooms::kUnseen;
  }
  if (p.rooms == agent::Privileged::Rooms::kNone) return p;
  const sim::NavGrid* nav = &scene.nav();
  p.room_at = [nav](const Eigen::Vector2d& x) {
    const cv::Point c = nav->spec().ToCell(x);
    if (!nav->spec().InBounds(c)) return -1;
    return nav->room_type().at<int32_t>(c.y, c.x);
  };
  return p;
}

namespace {

// The rooms holding an instance of the episode's target that can be seen
// (with view points), and the count of such instances.
std::set<int> TargetRooms(const sim::SceneModel& scene, const sim::Episode& episode, int* instances) {
  const scenes::Layout& layout = scene.layout();
  std::set<int> target_rooms;
  for (const scenes::ObjectInstance& o : layout.objects) {
    if (o.category != episode.target || scene.nav().ViewPoints(o.id).empty()) continue;
    if (instances) ++*instances;
    int room = o.room;
    if (scenes::RoomIndex(layout, room) < 0) {
      room = -1;
      for (const scenes::Room& r : layout.rooms) {
        if (scenes::Contains(r.polygon, o.position.head<2>())) room = r.id;
      }
    }
    if (room >= 0) target_rooms.insert(room);
  }
  return target_rooms;
}

// The room whose floor holds the point (-1: none).
int RoomAt(const scenes::Layout& layout, double x, double y) {
  int at = -1;
  for (const scenes::Room& r : layout.rooms) {
    if (scenes::Contains(r.polygon, scenes::Vec2(x, y))) at = r.id;
  }
  return at;
}

bool Passage(api::RoomType t) {
  return t == api::RoomType::kHallway || t == api::RoomType::kEntryway || t == api::RoomType::kStairs;
}

}  // namespace

int RoomsBeforeTarget(const sim::SceneModel& scene, const sim::Episode& episode,
                      const std::vector<api::Pose>& trajectory) {
  const scenes::Layout& layout = scene.layout();
  const std::set<int> target_rooms = TargetRooms(scene, episode, nullptr);
  const int start = RoomAt(layout, episode.start.x, episode.start.y);
  if (start < 0 || target_rooms.empty()) return -1;
  if (target_rooms.count(start)) return 0;
  std::set<int> entered;
  for (const api::Pose& p : trajectory) {
    const int r = RoomAt(layout, p.x, p.y);
    if (r < 0 || r == start) continue;
    if (target_rooms.count(r)) break;
    const int i = scenes::RoomIndex(layout, r);
    if (i >= 0 && !Passage(layout.rooms[static_cast<size_t>(i)].type)) entered.insert(r);
  }
  return static_cast<int>(entered.size());
}

std::vector<int> GoalsLedToTarget(const sim::SceneModel& scene, const sim::Episode& episode,
                                  const std::vector<api::Pose>& trajectory, const std::vector<agent::GoalChoice>& goals) {
  std::vector<int> led(goals.size(), -1);
  const scenes::Layout& layout = scene.layout();
  const std::set<int> target_rooms = TargetRooms(scene, episode, nullptr);
  if (target_rooms.empty()) return led;
  auto in_target = [&](size_t k) {
    return target_rooms.count(RoomAt(layout, trajectory[k].x, trajectory[k].y)) > 0;
  };
  const long n = static_cast<long>(trajectory.size());
  for (size_t i = 0; i < goals.size(); ++i) {
    const long s = goals[i].step;
    if (s < 0 || s >= n || in_target(static_cast<size_t>(s))) continue;
    const long end = i + 1 < goals.size() ? std::min<long>(goals[i + 1].step, n - 1) : n - 1;
    // Replaced at its own step (never followed), or chosen at the last step: unknown.
    if (end <= s) continue;
    led[i] = 0;
    for (long k = s + 1; k <= end; ++k) {
      if (in_target(static_cast<size_t>(k))) {
        led[i] = 1;
        break;
      }
    }
  }
  return led;
}

EpisodeContext DescribeEpisode(const sim::SceneModel& scene, const sim::Episode& episode) {
  const scenes::Layout& layout = scene.layout();
  EpisodeContext out;
  out.house_rooms = static_cast<int>(layout.rooms.size());
  // The rooms of the target's instances that can be seen.
  const std::set<int> target_rooms = TargetRooms(scene, episode, &out.target_instances);
  const int start = RoomAt(layout, episode.start.x, episode.start.y);
  if (start < 0 || target_rooms.empty()) return out;
  // Breadth first over the doors that join two rooms.
  std::map<int, std::vector<int>> next;
  for (const scenes::Opening& d : layout.doors) {
    if (d.rooms.size() != 2) continue;
    next[d.rooms[0]].push_back(d.rooms[1]);
    next[d.rooms[1]].push_back(d.rooms[0]);
  }
  std::map<int, int> hops{{start, 0}};
  std::deque<int> queue{start};
  while (!queue.empty()) {
    const int r = queue.front();
    queue.pop_front();
    if (target_rooms.count(r)) {
      out.rooms_to_target = hops[r];
      return out;
    }
    for (int n : next[r]) {
      if (hops.emplace(n, hops[r] + 1).second) queue.push_back(n);
    }
  }
  return out;
}

}  // namespace zsn::bench
