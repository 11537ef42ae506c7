#include "core/grid_search.h"

#include "core/error.h"

#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <queue>
#include <utility>

namespace zsn::api {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

bool Inside(const cv::Mat& m, int x, int y) { return x >= 0 && y >= 0 && x < m.cols && y < m.rows; }

// The one Dijkstra: `parent` may be null (not recorded).
size_t Dijkstra(const cv::Mat& mask, const std::vector<cv::Point>& sources, double cell, const cv::Mat& weight,
                size_t max_settled, cv::Mat& dist, cv::Mat* parent, bool* capped) {
  dist = cv::Mat(mask.rows, mask.cols, CV_32F, cv::Scalar(kInf));
  if (parent) *parent = cv::Mat(mask.rows, mask.cols, CV_32S, cv::Scalar(-1));
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (const cv::Point& p : sources) {
    if (!Inside(mask, p.x, p.y) || !mask.at<uint8_t>(p)) continue;
    dist.at<float>(p) = 0.0f;
    queue.push({0.0f, p.y * mask.cols + p.x});
  }
  const float straight = static_cast<float>(cell);
  const float diagonal = static_cast<float>(cell * std::sqrt(2.0));
  const bool weighted = !weight.empty();
  size_t settled = 0;
  if (capped) *capped = false;
  while (!queue.empty()) {
    const auto [d, index] = queue.top();
    queue.pop();
    const int y = index / mask.cols;
    const int x = index % mask.cols;
    if (d > dist.at<float>(y, x)) continue;
    if (max_settled > 0 && settled >= max_settled) {
      if (capped) *capped = true;
      break;
    }
    ++settled;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const int nx = x + dx;
        const int ny = y + dy;
        if (!Inside(mask, nx, ny) || !mask.at<uint8_t>(ny, nx)) continue;
        if (dx && dy && (!mask.at<uint8_t>(y, nx) || !mask.at<uint8_t>(ny, x))) continue;
        float step = (dx && dy) ? diagonal : straight;
        if (weighted) step *= weight.at<float>(ny, nx);
        const float nd = d + step;
        float& cur = dist.at<float>(ny, nx);
        if (nd < cur) {
          cur = nd;
          if (parent) parent->at<int>(ny, nx) = index;
          queue.push({nd, ny * mask.cols + nx});
        }
      }
    }
  }
  return settled;
}

}  // namespace

cv::Size GridCells(double width, double height, double cell, const std::string& what) {
  if (!(cell > 0.0) || !std::isfinite(cell)) throw FormatError(what + ": the grid's cell size must be positive");
  if (!(width >= 0.0 && height >= 0.0 && width <= kMaxGridSpan && height <= kMaxGridSpan)) {
    throw FormatError(what + ": spans " + std::to_string(width) + " x " + std::to_string(height) +
                      " m; a grid may span at most " + std::to_string(static_cast<int>(kMaxGridSpan)) + " m a side");
  }
  const double cols = std::ceil(width / cell), rows = std::ceil(height / cell);
  if (cols * rows > kMaxGridCells) {
    throw FormatError(what + ": a grid of " + std::to_string(static_cast<int64_t>(cols)) + " x " +
                      std::to_string(static_cast<int64_t>(rows)) + " cells is too large");
  }
  return cv::Size(std::max(1, static_cast<int>(cols)), std::max(1, static_cast<int>(rows)));
}

cv::Mat GeodesicDistances(const cv::Mat& mask, const std::vector<cv::Point>& sources, double cell) {
  cv::Mat dist;
  Dijkstra(mask, sources, cell, cv::Mat(), 0, dist, nullptr, nullptr);
  return dist;
}

cv::Mat AnyAngleDistances(const cv::Mat& mask, const std::vector<cv::Point>& sources, double cell) {
  const int cols = mask.cols, rows = mask.rows;
  const size_t count = static_cast<size_t>(rows) * cols;
  std::vector<double> g(count, std::numeric_limits<double>::infinity());
  std::vector<int> parent(count, -1);
  std::vector<uint8_t> closed(count, 0);
  auto point = [cols](int index) { return cv::Point(index % cols, index / cols); };
  auto length = [&](int a, int b) {
    const cv::Point p = point(a), q = point(b);
    return cell * std::hypot(static_cast<double>(p.x - q.x), static_cast<double>(p.y - q.y));
  };
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (const cv::Point& p : sources) {
    if (!Inside(mask, p.x, p.y) || !mask.at<uint8_t>(p)) continue;
    const int index = p.y * cols + p.x;
    g[index] = 0.0;
    parent[index] = index;
    queue.push({0.0, index});
  }
  // The 8 neighbours a step may reach: passable, and a diagonal not cutting a blocked corner.
  auto neighbours = [&](int index, auto&& visit) {
    const int x = index % cols, y = index / cols;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const int nx = x + dx, ny = y + dy;
        if (!Inside(mask, nx, ny) || !mask.at<uint8_t>(ny, nx)) continue;
        if (dx && dy && (!mask.at<uint8_t>(y, nx) || !mask.at<uint8_t>(ny, x))) continue;
        visit(ny * cols + nx);
      }
    }
  };
  while (!queue.empty()) {
    const double d = queue.top().first;
    const int s = queue.top().second;  // not a structured binding: the lambdas below capture it
    queue.pop();
    if (closed[s] || d > g[s]) continue;
    // Lazy Theta*: the segment from the parent was assumed in sight when s was
    // reached; where it is not, s takes the best closed neighbour instead.
    if (parent[s] != s && !LineOfSight(mask, point(parent[s]), point(s))) {
      double best = std::numeric_limits<double>::infinity();
      int best_parent = -1;
      neighbours(s, [&](int n) {
        if (!closed[n]) return;
        const double via = g[n] + length(n, s);
        if (via < best) {
          best = via;
          best_parent = n;
        }
      });
      ZSN_CHECK(best_parent >= 0);  // s was reached from a closed neighbour
      g[s] = best;
      parent[s] = best_parent;
    }
    closed[s] = 1;
    const int from = parent[s];
    neighbours(s, [&](int n) {
      if (closed[n]) return;
      const double via = g[from] + length(from, n);  // the segment's sight is checked when n is taken
      if (via < g[n]) {
        g[n] = via;
        parent[n] = from;
        queue.push({via, n});
      }
    });
  }
  cv::Mat dist(rows, cols, CV_32F);
  for (size_t i = 0; i < count; ++i) dist.at<float>(static_cast<int>(i / cols), static_cast<int>(i % cols)) = static_cast<float>(g[i]);
  return dist;
}

DistanceField WeightedDistances(const cv::Mat& mask, const std::vector<cv::Point>& sources, double cell,
                                const cv::Mat& weight, size_t max_settled) {
  DistanceField f;
  f.settled = Dijkstra(mask, sources, cell, weight, max_settled, f.cost, &f.parent, &f.capped);
  return f;
}

std::vector<cv::Point> DistanceField::PathTo(const cv::Point& goal) const {
  std::vector<cv::Point> path;
  if (!Reached(goal)) return path;
  int index = goal.y * cost.cols + goal.x;
  const size_t limit = static_cast<size_t>(cost.rows) * cost.cols;
  while (index >= 0 && path.size() <= limit) {
    path.emplace_back(index % cost.cols, index / cost.cols);
    index = parent.at<int>(index / cost.cols, index % cost.cols);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

std::optional<cv::Point> NearestPassable(const cv::Mat& mask, const cv::Point& c, int radius) {
  if (Inside(mask, c.x, c.y) && mask.at<uint8_t>(c)) return c;
  std::optional<cv::Point> best;
  int best_d2 = radius * radius + 1;
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const int d2 = dx * dx + dy * dy;
      if (d2 >= best_d2) continue;  // scanned row by row: an equal one found earlier wins
      const int x = c.x + dx, y = c.y + dy;
      if (!Inside(mask, x, y) || !mask.at<uint8_t>(y, x)) continue;
      best_d2 = d2;
      best = cv::Point(x, y);
    }
  }
  return best;
}

bool LineOfSight(const cv::Mat& mask, const cv::Point& a, const cv::Point& b) {
  auto ok = [&](int x, int y) { return Inside(mask, x, y) && mask.at<uint8_t>(y, x) != 0; };
  // Amanatides-Woo traversal from the centre of a to the centre of b; where the
  // segment passes exactly through a corner both side cells must be passable.
  int x = a.x, y = a.y;
  const int dx = b.x - a.x, dy = b.y - a.y;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const int nx = std::abs(dx), ny = std::abs(dy);
  if (!ok(x, y)) return false;
  // Parametrise by 2*n steps so every crossing lies on integers: crossing i of x at (2i+1)*ny.
  int ix = 0, iy = 0;
  while (ix < nx || iy < ny) {
    const long tx = static_cast<long>(2 * ix + 1) * ny;  // compared scaled by nx*ny
    const long ty = static_cast<long>(2 * iy + 1) * nx;
    if (ix < nx && (iy >= ny || tx < ty)) {
      x += sx;
      ++ix;
    } else if (iy < ny && (ix >= nx || ty < tx)) {
      y += sy;
      ++iy;
    } else {  // through a corner
      if (!ok(x + sx, y) || !ok(x, y + sy)) return false;
      x += sx;
      y += sy;
      ++ix;
      ++iy;
    }
    if (!ok(x, y)) return false;
  }
  return true;
}

}  // namespace zsn::api
