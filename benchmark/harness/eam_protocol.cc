#include "benchmark/harness/eam_protocol.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "agent/diffusion/training/rasterize.h"
#include "agent/eam/inpainter_input.h"
#include "agent/eam/plan_window.h"
#include "core/error.h"
#include "core/taxonomy.h"

namespace zsn::bench {
namespace {

namespace diffusion = agent::diffusion;
namespace eam = agent::eam;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The true room type at a map cell's centre (-1 outside every room).
int TruthAt(const agent::RoomTypeMap& map, const RoomTruth& truth, int r, int c) {
  const Eigen::Vector2d p = map.Center(r, c);
  const int tc = static_cast<int>(std::floor((p.x() - truth.origin.x()) / truth.cell));
  const int tr = static_cast<int>(std::floor((p.y() - truth.origin.y()) / truth.cell));
  if (tr < 0 || tc < 0 || tr >= truth.room_type.rows || tc >= truth.room_type.cols) return -1;
  return truth.room_type.at<int32_t>(tr, tc);
}

double Ratio(int a, int b) { return b > 0 ? static_cast<double>(a) / b : kNan; }

eam::GridGeometry Geometry(const agent::RoomTypeMap& m) { return {m.origin, m.cell, m.rows, m.cols}; }

// Model cells the map has seen at least half of.
std::vector<uint8_t> SeenWindowCells(const agent::RoomTypeMap& map, const eam::PlanWindow& window) {
  const std::vector<std::vector<int>> cover = eam::WindowCover(window, Geometry(map));
  std::vector<uint8_t> seen(cover.size(), 0);
  for (size_t j = 0; j < cover.size(); ++j) {
    int n = 0;
    for (int i : cover[j]) n += map.observed[i] != 0;
    seen[j] = !cover[j].empty() && 2 * n >= static_cast<int>(cover[j].size());
  }
  return seen;
}

// A cell of `g` is of class k within one cell (8-neighbourhood).
bool Near(const diffusion::PlanGrid& g, int j, int k) {
  const int r = j / g.size, c = j % g.size;
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      if (g.InBounds(r + dr, c + dc) && g.at(r + dr, c + dc) == k) return true;
    }
  }
  return false;
}

}  // namespace

double PerfectEpp(const agent::RoomTypeMap& map, const RoomTruth& truth) {
  int seen = 0, unseen = 0;
  for (int r = 0; r < map.rows; ++r) {
    for (int c = 0; c < map.cols; ++c) {
      if (TruthAt(map, truth, r, c) < 0) continue;
      (map.observed[static_cast<size_t>(r) * map.cols + c] ? seen : unseen) += 1;
    }
  }
  return Ratio(unseen, seen);
}

agent::RoomTypeMap OfflinePrediction(const agent::RoomTypeMap& map, const Eigen::Vector2d& robot,
                                     const scenes::Layout& layout, const diffusion::Inpainter& inpainter,
                                     double min_floor, bool window_on_robot, double min_prediction) {
  const eam::PlanWindow window =
      eam::InpainterWindow(map, robot, diffusion::kGridSize, diffusion::kCellSize, window_on_robot);
  diffusion::RasterizeOptions ro;
  ro.center = window.center;
  const diffusion::PlanGrid plan = diffusion::Rasterize(layout, ro);
  const std::vector<uint8_t> seen = SeenWindowCells(map, window);
  diffusion::PlanGrid observed(window.size, diffusion::kUnknown, window.cell);
  observed.name = "offline";
  for (size_t j = 0; j < seen.size(); ++j) {
    if (seen[j]) observed.cells[j] = plan.cells[j];
  }
  const diffusion::RoomPrediction pred = inpainter.Inpaint(observed);
  agent::RoomTypeMap out = map;
  const std::vector<int> back = eam::MapToWindow(Geometry(map), window);
  for (size_t i = 0; i < out.size(); ++i) {
    if (out.observed[i]) continue;
    out.predicted[i] = 0;
    out.type[i] = -1;
    const int j = back[i];
    if (j < 0) continue;
    const float floor = pred.floor.empty() ? 1.0f : pred.floor[j];
    if (floor < min_floor) continue;
    if (!pred.confidence.empty() && pred.confidence[j] < min_prediction) continue;
    out.type[i] = static_cast<int8_t>(pred.Argmax(j));
    out.predicted[i] = out.type[i] >= 0;
  }
  return out;
}

ShareScore ScoreAtShare(const agent::RoomTypeMap& map, const Eigen::Vector2d& robot, const RoomTruth& truth,
                        const scenes::Layout& layout, const diffusion::Inpainter* inpainter, double min_floor,
                        const eam::WallRule& rule, bool window_on_robot, double min_prediction) {
  ShareScore s;
  const RoomMapScore agent = ScoreRoomMap(map, truth);
  s.epp = agent.epp;
  s.suc = agent.suc;
  s.precision = agent.predicted_precision;
  s.true_rooms_suc = s.empty_rooms = std::nan("");
  int predicted = 0, outside = 0;
  for (int r = 0; r < map.rows; ++r) {
    for (int c = 0; c < map.cols; ++c) {
      const size_t i = static_cast<size_t>(r) * map.cols + c;
      if (map.observed[i] || !map.predicted[i]) continue;
      ++predicted;
      outside += TruthAt(map, truth, r, c) < 0;
    }
  }
  s.outside = Ratio(outside, predicted);
  s.perfect = PerfectEpp(map, truth);
  s.offline_epp = s.offline_precision = kNan;
  if (inpainter) {
    const RoomMapScore off = ScoreRoomMap(OfflinePrediction(map, robot, layout, *inpainter, min_floor, window_on_robot, min_prediction), truth);
    s.offline_epp = off.epp;
    s.offline_precision = off.predicted_precision;
  }
  // The inpainter's input against the plan on the same window.
  const eam::PlanWindow window =
      eam::InpainterWindow(map, robot, diffusion::kGridSize, diffusion::kCellSize, window_on_robot);
  diffusion::RasterizeOptions ro;
  ro.center = window.center;
  const diffusion::PlanGrid plan = diffusion::Rasterize(layout, ro);
  const diffusion::PlanGrid input = eam::InpainterInput(map, window, rule);
  const std::vector<uint8_t> seen = SeenWindowCells(map, window);
  int walls = 0, walls_right = 0, truth_walls = 0, truth_found = 0, typed = 0, typed_right = 0;
  for (size_t j = 0; j < input.cells.size(); ++j) {
    const int jj = static_cast<int>(j);
    if (input.cells[j] == diffusion::kWall) {
      ++walls;
      walls_right += Near(plan, jj, diffusion::kWall);
    }
    if (seen[j] && plan.cells[j] == diffusion::kWall) {
      ++truth_walls;
      truth_found += Near(input, jj, diffusion::kWall);
    }
    if (diffusion::IsRoom(input.cells[j])) {
      ++typed;
      typed_right += input.cells[j] == plan.cells[j];
    }
  }
  s.wall_precision = Ratio(walls_right, walls);
  s.wall_recall = Ratio(truth_found, truth_walls);
  s.input_rooms_right = Ratio(typed_right, typed);
  return s;
}

void TrueRoomLists(const agent::RoomTypeMap& map, const scenes::Layout& layout,
                   const eam::RoomClassifier& classifier, ShareScore& score) {
  if (map.object.size() != map.size() || map.observed.size() != map.size() || map.type.size() != map.size()) {
    throw Error("TrueRoomLists: the map's layers do not match its size");
  }
  const size_t rooms = layout.rooms.size();
  std::vector<std::set<int>> categories(rooms);
  std::vector<int> observed(rooms, 0);
  for (int r = 0; r < map.rows; ++r) {
    for (int c = 0; c < map.cols; ++c) {
      const size_t i = static_cast<size_t>(r) * map.cols + c;
      if (!map.observed[i] && map.object[i] < 0) continue;
      const Eigen::Vector2d p = map.Center(r, c);
      for (size_t k = 0; k < rooms; ++k) {
        if (!scenes::Contains(layout.rooms[k].polygon, scenes::Vec2{p.x(), p.y()})) continue;
        if (map.object[i] >= 0) categories[k].insert(map.object[i]);
        observed[k] += map.observed[i] != 0;
        break;
      }
    }
  }
  int total = 0, right = 0, empty = 0;
  for (size_t k = 0; k < rooms; ++k) {
    if (observed[k] == 0) continue;
    total += observed[k];
    if (categories[k].empty()) {
      empty += observed[k];
      continue;
    }
    std::vector<std::string> names;
    for (int category : categories[k]) names.emplace_back(api::ObjectCategoryText(static_cast<api::ObjectCategory>(category)));
    std::sort(names.begin(), names.end());
    const std::vector<double> p = classifier.Classify({names, nullptr});
    const int best = static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
    if (best == static_cast<int>(layout.rooms[k].type)) right += observed[k];
  }
  score.true_rooms_suc = Ratio(right, total);
  score.empty_rooms = Ratio(empty, total);
}

ListCeiling ClassifyRoomLists(const scenes::Layout& layout, const agent::eam::RoomClassifier& classifier) {
  ListCeiling out;
  for (const scenes::Room& room : layout.rooms) {
    std::vector<std::string> names;
    for (const scenes::ObjectInstance& o : layout.objects) {
      if (o.room == room.id) names.emplace_back(api::ObjectCategoryText(o.category));
    }
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    const double area = scenes::Area(room.polygon);
    ++out.rooms;
    out.area += area;
    if (names.empty()) continue;
    const std::vector<double> p = classifier.Classify({names, nullptr});
    const int best = static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
    if (best == static_cast<int>(room.type)) {
      ++out.rooms_right;
      out.area_right += area;
    }
  }
  return out;
}

}  // namespace zsn::bench
