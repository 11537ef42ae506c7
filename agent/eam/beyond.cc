#include "agent/eam/beyond.h"

#include <cmath>
#include <limits>
#include <queue>

#include "core/error.h"

namespace zsn::agent::eam {

std::vector<Beyond> RegionsBeyond(const EnvironmentalAttributesMap& eam, const std::vector<Frontier>& frontiers,
                                  const MapFrame& frame, const BeyondConfig& config) {
  if (!(config.depth >= 0.0) || !(config.context_depth >= 0.0)) {
    throw Error("RegionsBeyond: depth and context_depth must be >= 0");
  }
  std::vector<Beyond> out(frontiers.size());
  const int rows = eam.rows(), cols = eam.cols();
  const double cell = eam.cell();
  const double cell_area = cell * cell;
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> dist(static_cast<size_t>(rows) * cols, inf);
  std::vector<int> owner(dist.size(), -1);
  using Item = std::pair<float, int>;  // (distance, cell index); ties: the lower index
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  // Sources: the EAM cells of each frontier's cells (a cell on two frontiers
  // goes to the earlier one).
  for (size_t f = 0; f < frontiers.size(); ++f) {
    for (const cv::Point& oc : frontiers[f].cells) {
      const cv::Point c = eam.ToCell(frame.Center(oc));
      if (!eam.InBounds(c)) continue;
      const int i = c.y * cols + c.x;
      if (owner[i] >= 0) continue;
      owner[i] = static_cast<int>(f);
      dist[i] = 0.0f;
      open.push({0.0f, i});
    }
  }
  const float max_d = static_cast<float>(config.depth / cell);
  const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  const int dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const float step[8] = {1, 1, 1, 1, static_cast<float>(M_SQRT2), static_cast<float>(M_SQRT2),
                         static_cast<float>(M_SQRT2), static_cast<float>(M_SQRT2)};
  std::vector<uint8_t> done(dist.size(), 0);
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (done[i] || d > dist[i]) continue;
    done[i] = 1;
    const cv::Point c(i % cols, i / cols);
    for (int k = 0; k < 8; ++k) {
      const cv::Point n(c.x + dx[k], c.y + dy[k]);
      if (!eam.InBounds(n) || eam.state(n) != 0 || eam.seen(n)) continue;
      // No corner cut between two obstacles.
      if (k >= 4 && eam.state({c.x + dx[k], c.y}) == 2 && eam.state({c.x, c.y + dy[k]}) == 2) continue;
      const int j = n.y * cols + n.x;
      const float nd = d + step[k];
      if (nd > max_d || nd >= dist[j]) continue;
      dist[j] = nd;
      owner[j] = owner[i];
      open.push({nd, j});
    }
  }
  // The seen room at each frontier, for the context cells.
  std::vector<RoomVector> seen_room(frontiers.size());
  if (config.context_depth > 0.0) {
    for (size_t f = 0; f < frontiers.size(); ++f) seen_room[f] = eam.FrontierRooms(frontiers[f], frame);
  }
  const float context_d = static_cast<float>(config.context_depth / cell);
  for (size_t i = 0; i < dist.size(); ++i) {
    if (owner[i] < 0 || dist[i] <= 0.0f) continue;  // sources are the frontier's own (seen) cells
    Beyond& b = out[static_cast<size_t>(owner[i])];
    const cv::Point c(static_cast<int>(i % cols), static_cast<int>(i / cols));
    RoomVector rooms{};
    double floor = 0.0;
    if (eam.UnseenBelief(c, &rooms, &floor)) {
      for (int k = 0; k < kRooms; ++k) b.area[k] += static_cast<float>(floor * rooms[k] * cell_area);
      b.outside += (1.0 - floor) * cell_area;
      continue;
    }
    const RoomVector& s = seen_room[static_cast<size_t>(owner[i])];
    float sum = 0.0f;
    for (float x : s) sum += x;
    if (dist[i] <= context_d && sum > 0.0f) {
      for (int k = 0; k < kRooms; ++k) b.area[k] += static_cast<float>(s[k] / sum * cell_area);
      b.context += cell_area;
    } else {
      b.unknown += cell_area;
    }
  }
  return out;
}

}  // namespace zsn::agent::eam
