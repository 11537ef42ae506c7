#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <opencv2/imgproc.hpp>

#include "agent/diffusion/inpainter.h"
#include "core/error.h"

namespace zsn::agent::diffusion {

int RoomPrediction::Argmax(int cell) const {
  const float* p = at(cell);
  return static_cast<int>(std::max_element(p, p + kNumRooms) - p);
}

RoomPrediction StartPrediction(const PlanGrid& observed, const std::array<double, kNumRooms>& fill) {
  RoomPrediction out;
  out.size = observed.size;
  const size_t cells = observed.cells.size();
  out.prob.assign(cells * kNumRooms, 0.0f);
  out.confidence.assign(cells, 0.0f);
  const float top = static_cast<float>(*std::max_element(fill.begin(), fill.end()));
  for (size_t i = 0; i < cells; ++i) {
    float* p = out.at(static_cast<int>(i));
    if (IsRoom(observed.cells[i])) {
      p[observed.cells[i]] = 1.0f;
      out.confidence[i] = 1.0f;
    } else {
      for (int k = 0; k < kNumRooms; ++k) p[k] = static_cast<float>(fill[k]);
      out.confidence[i] = top;
    }
  }
  return out;
}

namespace {

// For every cell, the index of the nearest observed room cell and the distance
// in cells; index -1 when no room cell is observed.
void NearestRoom(const PlanGrid& g, std::vector<int>& index, std::vector<float>& dist) {
  const int n = g.size;
  cv::Mat src(n, n, CV_8U);
  bool any = false;
  for (int i = 0; i < n * n; ++i) {
    const bool room = IsRoom(g.cells[i]);
    src.data[i] = room ? 0 : 1;
    any = any || room;
  }
  index.assign(static_cast<size_t>(n) * n, -1);
  dist.assign(static_cast<size_t>(n) * n, std::numeric_limits<float>::infinity());
  if (!any) return;
  cv::Mat d, labels;
  cv::distanceTransform(src, d, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  // Labels number the zero pixels in raster order.
  std::vector<int> pixel_of_label(1, -1);
  for (int i = 0; i < n * n; ++i) {
    if (!src.data[i]) pixel_of_label.push_back(i);
  }
  for (int i = 0; i < n * n; ++i) {
    index[i] = pixel_of_label[labels.at<int>(i / n, i % n)];
    dist[i] = d.at<float>(i / n, i % n);
  }
}

void CheckObserved(const PlanGrid& g, int size, const std::string& who) {
  CheckGrid(g, size, /*allow_unknown=*/true, who + ": observed plan " + g.name);
}

class NearestRoomFill : public Inpainter {
 public:
  explicit NearestRoomFill(int size) : size_(size) {}
  std::string name() const override { return "nearest-room"; }
  RoomPrediction Inpaint(const PlanGrid& obs) const override {
    CheckObserved(obs, size_, name());
    std::array<double, kNumRooms> uniform;
    uniform.fill(1.0 / kNumRooms);
    RoomPrediction out = StartPrediction(obs, uniform);
    std::vector<int> index;
    std::vector<float> dist;
    NearestRoom(obs, index, dist);
    for (size_t i = 0; i < obs.cells.size(); ++i) {
      if (IsRoom(obs.cells[i]) || index[i] < 0) continue;
      float* p = out.at(static_cast<int>(i));
      std::fill(p, p + kNumRooms, 0.0f);
      p[obs.cells[index[i]]] = 1.0f;
      out.confidence[i] = 1.0f;
    }
    return out;
  }

 private:
  int size_;
};

class MajorityFill : public Inpainter {
 public:
  MajorityFill(const PlanPriors& priors, int size) : priors_(priors), size_(size) {}
  std::string name() const override { return "majority"; }
  RoomPrediction Inpaint(const PlanGrid& obs) const override {
    CheckObserved(obs, size_, name());
    std::array<double, kNumRooms> count{};
    int total = 0;
    for (uint8_t c : obs.cells) {
      if (IsRoom(c)) {
        ++count[c];
        ++total;
      }
    }
    const std::array<double, kNumRooms>& share = total > 0 ? count : priors_.area;
    const int best = static_cast<int>(std::max_element(share.begin(), share.end()) - share.begin());
    std::array<double, kNumRooms> fill{};
    fill[best] = 1.0;
    return StartPrediction(obs, fill);
  }

 private:
  PlanPriors priors_;
  int size_;
};

class AdjacencyFill : public Inpainter {
 public:
  AdjacencyFill(const PlanPriors& priors, int size, double continue_m)
      : priors_(priors), size_(size), continue_m_(continue_m) {}
  std::string name() const override { return "adjacency-prior"; }
  RoomPrediction Inpaint(const PlanGrid& obs) const override {
    CheckObserved(obs, size_, name());
    RoomPrediction out = StartPrediction(obs, priors_.area);
    std::vector<int> index;
    std::vector<float> dist;
    NearestRoom(obs, index, dist);
    const float reach = static_cast<float>(continue_m_ / obs.cell);
    for (size_t i = 0; i < obs.cells.size(); ++i) {
      if (IsRoom(obs.cells[i]) || index[i] < 0) continue;
      const int a = obs.cells[index[i]];
      float* p = out.at(static_cast<int>(i));
      if (dist[i] <= reach) {
        std::fill(p, p + kNumRooms, 0.0f);
        p[a] = 1.0f;
        out.confidence[i] = 1.0f;
      } else {
        for (int b = 0; b < kNumRooms; ++b) p[b] = static_cast<float>(priors_.adjacent[a][b]);
        out.confidence[i] = *std::max_element(p, p + kNumRooms);
      }
    }
    return out;
  }

 private:
  PlanPriors priors_;
  int size_;
  double continue_m_;
};

}  // namespace

PlanPriors CountPriors(const std::vector<PlanGrid>& train) {
  PlanPriors p;
  std::array<double, kNumRooms> area{};
  std::array<std::array<double, kNumRooms>, kNumRooms> adj{};
  for (const PlanGrid& g : train) {
    const int n = g.size;
    for (uint8_t c : g.cells) {
      if (IsRoom(c)) area[c] += 1.0;
    }
    // Rooms = 4-connected regions of one type; two rooms are next to each other
    // when a wall or door cell touches both (within its 3x3 neighbourhood).
    cv::Mat type(n, n, CV_32S, cv::Scalar(-1));
    for (int i = 0; i < n * n; ++i) type.at<int>(i / n, i % n) = IsRoom(g.cells[i]) ? g.cells[i] : -1;
    cv::Mat label(n, n, CV_32S, cv::Scalar(0));
    int next = 0;
    std::vector<int> label_type(1, -1);
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        if (type.at<int>(r, c) < 0 || label.at<int>(r, c)) continue;
        const int t = type.at<int>(r, c);
        label_type.push_back(t);
        ++next;
        std::vector<cv::Point> stack = {cv::Point(c, r)};
        label.at<int>(r, c) = next;
        while (!stack.empty()) {
          const cv::Point q = stack.back();
          stack.pop_back();
          const cv::Point nb[4] = {{q.x + 1, q.y}, {q.x - 1, q.y}, {q.x, q.y + 1}, {q.x, q.y - 1}};
          for (const cv::Point& m : nb) {
            if (m.x < 0 || m.y < 0 || m.x >= n || m.y >= n) continue;
            if (type.at<int>(m) != t || label.at<int>(m)) continue;
            label.at<int>(m) = next;
            stack.push_back(m);
          }
        }
      }
    }
    std::set<std::pair<int, int>> pairs;
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        const uint8_t k = g.at(r, c);
        if (k != kWall && k != kDoor) continue;
        std::set<int> near;
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            if (!g.InBounds(r + dr, c + dc)) continue;
            const int l = label.at<int>(r + dr, c + dc);
            if (l) near.insert(l);
          }
        }
        for (int a : near) {
          for (int b : near) {
            if (a < b) pairs.insert({a, b});
          }
        }
      }
    }
    for (const auto& [a, b] : pairs) {
      adj[label_type[a]][label_type[b]] += 1.0;
      adj[label_type[b]][label_type[a]] += 1.0;
    }
    ++p.plans;
  }
  double total = 0.0;
  for (double a : area) total += a;
  for (int k = 0; k < kNumRooms; ++k) p.area[k] = total > 0 ? area[k] / total : 1.0 / kNumRooms;
  for (int a = 0; a < kNumRooms; ++a) {
    double row = 0.0;
    for (double v : adj[a]) row += v;
    for (int b = 0; b < kNumRooms; ++b) {
      // A type never seen next to anything falls back to the area shares.
      p.adjacent[a][b] = row > 0 ? adj[a][b] / row : p.area[b];
    }
  }
  return p;
}

std::unique_ptr<Inpainter> MakeNearestRoomFill(int size) { return std::make_unique<NearestRoomFill>(size); }
std::unique_ptr<Inpainter> MakeMajorityFill(const PlanPriors& priors, int size) {
  return std::make_unique<MajorityFill>(priors, size);
}
std::unique_ptr<Inpainter> MakeAdjacencyFill(const PlanPriors& priors, int size, double continue_m) {
  return std::make_unique<AdjacencyFill>(priors, size, continue_m);
}

}  // namespace zsn::agent::diffusion
