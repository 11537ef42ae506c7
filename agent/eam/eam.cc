#include "agent/eam/eam.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <set>
#include <cstdlib>

#include <opencv2/imgproc.hpp>

#include "agent/eam/inpainter_input.h"
#include "agent/eam/plan_window.h"
#include "agent/sbert/rooms.h"
#include "core/error.h"

namespace zsn::agent::eam {
namespace {

float Sum(const float* v) { return std::accumulate(v, v + kRooms, 0.0f); }

int Argmax(const float* v) {
  if (Sum(v) <= 0.0f) return -1;
  return static_cast<int>(std::max_element(v, v + kRooms) - v);
}

// How sure a room vector is: 1 - H(p) / log R, in [0, 1].
double Sureness(const std::vector<double>& p) {
  double h = 0.0;
  for (double x : p) {
    if (x > 0.0) h -= x * std::log(x);
  }
  return std::max(0.0, 1.0 - h / std::log(static_cast<double>(kRooms)));
}

// Room cores on a clearance map (cells to the nearest obstacle): the parts of
// the free space farther than `start` from every obstacle, and, going up in
// steps of 2 cells, a part that splits into two or more parts of at least 6
// cells is replaced by them (two rooms joined by an opening wider than a
// door). `labels` (CV_32S): 0 or the core's label; returns the labels + 1.
int RegionCores(const cv::Mat& clearance, double start, cv::Mat& labels) {
  constexpr int kMinCells = 6;
  cv::Mat core = clearance > start;
  int n = cv::connectedComponents(core, labels, 8, CV_32S);
  double highest = 0.0;
  cv::minMaxLoc(clearance, nullptr, &highest);
  for (double t = start + 2.0; t < highest; t += 2.0) {
    cv::Mat finer, stats, centroids;
    const int m = cv::connectedComponentsWithStats(clearance > t, finer, stats, centroids, 8, CV_32S);
    // The finer parts large enough, by the part of `labels` they lie in.
    std::map<int, std::vector<int>> inside;
    for (int k = 1; k < m; ++k) {
      if (stats.at<int32_t>(k, cv::CC_STAT_AREA) < kMinCells) continue;
      const int x = stats.at<int32_t>(k, cv::CC_STAT_LEFT), y = stats.at<int32_t>(k, cv::CC_STAT_TOP);
      const int w = stats.at<int32_t>(k, cv::CC_STAT_WIDTH), h = stats.at<int32_t>(k, cv::CC_STAT_HEIGHT);
      for (int r = y; r < y + h; ++r) {
        bool done = false;
        for (int c = x; c < x + w && !done; ++c) {
          if (finer.at<int32_t>(r, c) != k) continue;
          inside[labels.at<int32_t>(r, c)].push_back(k);
          done = true;
        }
        if (done) break;
      }
    }
    std::map<int, int> split;  // finer part -> its new label
    std::set<int> replaced;
    for (const auto& [parent, parts] : inside) {
      if (parts.size() < 2) continue;
      replaced.insert(parent);
      for (int k : parts) split[k] = n++;
    }
    if (replaced.empty()) continue;
    for (int r = 0; r < labels.rows; ++r) {
      for (int c = 0; c < labels.cols; ++c) {
        int32_t& l = labels.at<int32_t>(r, c);
        if (!replaced.count(l)) continue;
        const auto it = split.find(finer.at<int32_t>(r, c));
        l = it != split.end() ? it->second : 0;
      }
    }
  }
  return n;
}

}  // namespace

EnvironmentalAttributesMap::EnvironmentalAttributesMap(const OccupancyMap& occupancy, const EamConfig& config,
                                                       std::shared_ptr<const RoomClassifier> classifier,
                                                       std::shared_ptr<const diffusion::Inpainter> inpainter)
    : EnvironmentalAttributesMap(occupancy.origin(), occupancy.config().size, config, std::move(classifier),
                                 std::move(inpainter)) {}

EnvironmentalAttributesMap::EnvironmentalAttributesMap(const Eigen::Vector2d& origin, double map_size,
                                                       const EamConfig& config,
                                                       std::shared_ptr<const RoomClassifier> classifier,
                                                       std::shared_ptr<const diffusion::Inpainter> inpainter)
    : config_(config), classifier_(std::move(classifier)), inpainter_(std::move(inpainter)), origin_(origin) {
  if (config_.cell <= 0.0 || map_size <= 0.0) throw Error("EAM: cell and map size must be > 0");
  if (config_.stride < 1 || config_.classify_every < 1 || config_.propagate_every < 1 || config_.iterations < 0) {
    throw Error("EAM: stride, classify_every and propagate_every must be >= 1, iterations >= 0");
  }
  rows_ = cols_ = static_cast<int>(std::ceil(map_size / config_.cell - 1e-9));
  const size_t n = static_cast<size_t>(rows_) * cols_;
  seen_.assign(n, 0);
  state_.assign(n, 0);
  tall_.assign(n, 0);
  narrow_.assign(n, 0);
  region_.assign(n, 0);
  region_class_.assign(n, -1);
  evidence_.assign(n * kRooms, 0.0f);
  room_.assign(n * kRooms, 0.0f);
  pred_.assign(n * kRooms, 0.0f);
  pred_conf_.assign(n, 0.0f);
  pred_floor_.assign(n, -1.0f);  // -1: never inside an inpainter window
  if (!(config_.seen_prediction >= 0.0 && config_.seen_prediction <= 1.0)) {
    throw Error("EAM: eam_seen_prediction must lie in [0, 1], not " + std::to_string(config_.seen_prediction));
  }
  if (config_.seen_prediction > 0.0 && config_.diffusion && inpainter_) {
    seen_pred_.assign(n * kRooms, 0.0f);
    seen_pred_floor_.assign(n, -1.0f);
  }
  objects_.assign(n * kObjects, 0.0f);
}

cv::Point EnvironmentalAttributesMap::ToCell(const Eigen::Vector2d& p) const {
  return cv::Point(static_cast<int>(std::floor((p.x() - origin_.x()) / config_.cell)),
                   static_cast<int>(std::floor((p.y() - origin_.y()) / config_.cell)));
}

std::vector<double> EnvironmentalAttributesMap::Classify(const std::vector<std::string>& objects) {
  const std::string key = sbert::Describe(objects);
  auto it = cache_.find(key);
  if (it == cache_.end()) {
    ++stats_.classifications;
    std::vector<double> p = classifier_->Classify({objects, nullptr});
    if (p.size() != static_cast<size_t>(kRooms)) throw Error("EAM: room classifier " + classifier_->name() + " gave a vector of the wrong size");
    it = cache_.emplace(key, std::move(p)).first;
  }
  return it->second;
}

void EnvironmentalAttributesMap::Update(const api::Observation& o, const api::SensorSpec& sensor,
                                        const std::vector<Detection>& detections,
                                        const std::function<MapFrame()>& occupancy) {
  Observe(o, sensor, detections);
  Refresh(Eigen::Vector2d(o.pose.x, o.pose.y), occupancy);
}

void EnvironmentalAttributesMap::Refresh(const Eigen::Vector2d& robot, const std::function<MapFrame()>& occupancy) {
  const bool propagate = stats_.frames - last_propagate_frame_ >= config_.propagate_every;
  bool predict = false;
  if (oracle_.empty() && config_.diffusion && inpainter_ && stats_.frames - last_predict_frame_ >= config_.diffusion_min_gap) {
    const cv::Point rc = ToCell(robot);
    const int here = InBounds(rc) && seen_[Index(rc)] ? Argmax(Observed(Index(rc))) : -1;
    const bool periodic = config_.diffusion_every > 0 && stats_.frames - last_predict_frame_ >= config_.diffusion_every;
    predict = periodic || (here >= 0 && here != last_robot_room_);
    if (predict) last_robot_room_ = here;
  }
  if (!propagate && !predict) return;
  SetOccupancy(occupancy());
  if (propagate) {
    last_propagate_frame_ = stats_.frames;
    Propagate(config_.iterations);
    if (config_.regions) ClassifyRegions(region_rect_, region_of_cell_);
  }
  if (predict) Predict(robot);
}

void EnvironmentalAttributesMap::Observe(const api::Observation& o, const api::SensorSpec& s,
                                         const std::vector<Detection>& detections) {
  ++stats_.frames;
  std::vector<size_t> view, write;  // the cells in view; those the frame's room vector is written on
  if (!ObserveView(o, s, &view, &write)) return;
  ObserveObjects(o, s, detections, view);
  // Room-type layer: C_t, classified, written on the near floor.
  if (!classifier_ || (stats_.frames - 1) % config_.classify_every != 0) return;
  if (classifier_->reads_pixels()) {
    WriteFrameRooms(o, write);
  } else {
    WriteDescribedRooms(detections, Eigen::Vector2d(o.pose.x, o.pose.y), write);
  }
}

// The view fan on the grid: the cells seen (marked seen) and the near ones
// within write_range (not walls) that a room vector is written on; false
// when the eye is off the grid.
bool EnvironmentalAttributesMap::ObserveView(const api::Observation& o, const api::SensorSpec& s,
                                             std::vector<size_t>* view, std::vector<size_t>* write) {
  const Eigen::Vector2d eye(o.pose.x, o.pose.y);
  const cv::Point ec = ToCell(eye);
  const int reach = static_cast<int>(std::ceil(s.max_depth / config_.cell)) + 2;
  const cv::Rect local = cv::Rect(ec.x - reach, ec.y - reach, 2 * reach + 1, 2 * reach + 1) & cv::Rect(0, 0, cols_, rows_);
  if (local.empty()) return false;
  // The view fan: the eye, then each sampled column's farthest point of a
  // surface (a reading clamped at max_depth hit nothing: through a window it
  // is not the floor outside that is seen); and the same clipped to
  // write_range.
  auto local_point = [&](const Eigen::Vector2d& p) {
    const cv::Point c = ToCell(p);
    return cv::Point(c.x - local.x, c.y - local.y);
  };
  std::vector<cv::Point> fan{local_point(eye)}, near{local_point(eye)};
  const int stride = config_.stride;
  const api::BackProjector back_project(o.pose, s);
  for (int col = stride / 2; col < o.depth.width; col += stride) {
    double best = 0.0;
    Eigen::Vector2d far = eye;
    for (int row = stride / 2; row < o.depth.height; row += stride) {
      const double z = o.depth.at(row, col);
      if (z <= s.min_depth + 1e-3 || z >= s.max_depth - 1e-3) continue;
      const Eigen::Vector3d p = back_project(row, col, z);
      if (p.z() >= kWallBandLow && p.z() <= kWallBandHigh) {
        const cv::Point tc = ToCell(p.head<2>());
        if (InBounds(tc)) tall_[Index(tc)] = 1;
      }
      const double d = std::hypot(p.x() - eye.x(), p.y() - eye.y());
      if (d > best) {
        best = d;
        far = p.head<2>();
      }
    }
    fan.push_back(local_point(far));
    near.push_back(local_point(best > config_.write_range ? eye + (far - eye) * (config_.write_range / best) : far));
  }
  cv::Mat fan_mask = cv::Mat::zeros(local.size(), CV_8U), near_mask = cv::Mat::zeros(local.size(), CV_8U);
  if (fan.size() >= 3) {
    cv::fillPoly(fan_mask, std::vector<std::vector<cv::Point>>{fan}, cv::Scalar(1), cv::LINE_8);
    cv::fillPoly(near_mask, std::vector<std::vector<cv::Point>>{near}, cv::Scalar(1), cv::LINE_8);
  }
  for (int r = 0; r < local.height; ++r) {
    const uint8_t* f = fan_mask.ptr<uint8_t>(r);
    const uint8_t* w = near_mask.ptr<uint8_t>(r);
    for (int c = 0; c < local.width; ++c) {
      if (!f[c] && !w[c]) continue;
      const size_t i = static_cast<size_t>(local.y + r) * cols_ + local.x + c;
      view->push_back(i);
      if (w[c] && state_[i] != 2) write->push_back(i);
      if (!seen_[i]) {
        seen_[i] = 1;
        known_ = known_.empty() ? cv::Rect(local.x + c, local.y + r, 1, 1) : known_ | cv::Rect(local.x + c, local.y + r, 1, 1);
      }
    }
  }
  return true;
}

void EnvironmentalAttributesMap::ObserveObjects(const api::Observation& o, const api::SensorSpec& s,
                                                const std::vector<Detection>& detections,
                                                const std::vector<size_t>& view) {
  const api::BackProjector back_project(o.pose, s);
  // Object layer: misses on every seen cell, then hits under the masks.
  const float miss = static_cast<float>(config_.miss);
  for (size_t i : view) {
    float* v = objects_.data() + i * kObjects;
    for (int k = 0; k < kObjects; ++k) v[k] = std::max(0.0f, v[k] - miss);
  }
  const float top = static_cast<float>(config_.max_logodds);
  std::vector<size_t> hit;
  for (const Detection& d : detections) {
    if (d.pixels.empty()) continue;
    hit.clear();
    const size_t step = std::max<size_t>(1, d.pixels.size() / static_cast<size_t>(std::max(1, config_.mask_samples)));
    for (size_t j = 0; j < d.pixels.size(); j += step) {
      const int row = d.pixels[j] / o.depth.width, col = d.pixels[j] % o.depth.width;
      const double z = o.depth.at(row, col);
      if (z <= s.min_depth + 1e-3 || z >= s.max_depth - 1e-3) continue;
      const cv::Point c = ToCell(back_project(row, col, z).head<2>());
      if (InBounds(c)) hit.push_back(Index(c));
    }
    std::sort(hit.begin(), hit.end());
    hit.erase(std::unique(hit.begin(), hit.end()), hit.end());
    const float gain = static_cast<float>(config_.hit * d.score);
    for (size_t i : hit) {
      float& v = objects_[i * kObjects + static_cast<int>(d.category)];
      v = std::min(top, v + gain);
    }
  }
}

void EnvironmentalAttributesMap::WriteFrameRooms(const api::Observation& o, const std::vector<size_t>& write) {
  // A frame's answer, from its pixels, on the whole near view (there is no
  // object to centre it on).
  ++stats_.classifications;
  ++stats_.descriptions;
  FrameEvidence evidence;
  evidence.rgb = &o.rgb;
  const std::vector<double> p = classifier_->Classify(evidence);
  if (p.size() != static_cast<size_t>(kRooms)) throw Error("EAM: room classifier " + classifier_->name() + " gave a vector of the wrong size");
  const double w = Sureness(p);
  if (w <= 0.0) return;
  for (size_t i : write) {
    float* e = evidence_.data() + i * kRooms;
    for (int k = 0; k < kRooms; ++k) e[k] += static_cast<float>(w * p[k]);
    ResetRoomFromEvidence(i);
  }
}

// The frame's objects' descriptions (the whole C_t, per region, or per
// object), classified and written around the objects described.
void EnvironmentalAttributesMap::WriteDescribedRooms(const std::vector<Detection>& detections, const Eigen::Vector2d& eye,
                                                     const std::vector<size_t>& write) {
  std::vector<const Detection*> seen_objects;
  for (const Detection& d : detections) {
    if (d.score >= config_.min_score) seen_objects.push_back(&d);
  }
  if (seen_objects.empty()) return;
  ++stats_.descriptions;
  auto describe = [](std::vector<std::string> names) {
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    return names;
  };
  // The descriptions: the whole frame's C_t, or with local_radius > 0 one per
  // detected object, of the objects within local_radius of it (a frame that
  // sees into the next room then describes each room apart).
  struct Group {
    std::vector<double> p;
    double weight = 0.0;
    std::vector<Eigen::Vector2d> origins;  // written around these
    int region = -1;                       // written on this region's cells only (-1: any cell)
  };
  std::vector<Group> groups;
  std::vector<std::string> all;
  for (const Detection* d : seen_objects) all.emplace_back(api::ObjectCategoryText(d->category));
  if (config_.local_radius <= 0.0) {
    Group g;
    g.p = Classify(describe(all));
    for (const Detection* d : seen_objects) g.origins.push_back(d->position.head<2>());
    groups.push_back(std::move(g));
    if (config_.regions) {
      // One description per region of the frame's objects; the whole C_t
      // stays for the cells not yet in a region (region 0).
      groups.back().region = 0;
      std::map<int, std::vector<const Detection*>> by_region;
      for (const Detection* d : seen_objects) {
        const int r = RegionOf(d->position.head<2>(), eye);
        if (r > 0) by_region[r].push_back(d);
      }
      for (const auto& [region, members] : by_region) {
        std::vector<std::string> names;
        Group rg;
        for (const Detection* d : members) {
          names.emplace_back(api::ObjectCategoryText(d->category));
          rg.origins.push_back(d->position.head<2>());
        }
        rg.p = Classify(describe(names));
        rg.region = region;
        groups.push_back(std::move(rg));
      }
    }
  } else {
    for (const Detection* a : seen_objects) {
      std::vector<std::string> names;
      for (const Detection* b : seen_objects) {
        if ((a->position - b->position).norm() <= config_.local_radius) names.emplace_back(api::ObjectCategoryText(b->category));
      }
      Group g;
      g.p = Classify(describe(names));
      g.origins.push_back(a->position.head<2>());
      groups.push_back(std::move(g));
    }
  }
  last_description_ = sbert::Describe(all);
  for (Group& g : groups) g.weight = Sureness(g.p);
  const double sigma = config_.object_radius;
  for (size_t i : write) {
    const Eigen::Vector2d c = origin_ + Eigen::Vector2d((i % cols_ + 0.5) * config_.cell, (i / cols_ + 0.5) * config_.cell);
    float* e = evidence_.data() + i * kRooms;
    bool wrote = false;
    for (const Group& g : groups) {
      if (g.weight <= 0.0 || (g.region >= 0 && g.region != region_[i])) continue;
      double near = 1.0;
      if (sigma > 0.0) {
        // Object-centric: the nearer the group's object, the more the cell takes.
        near = 0.0;
        for (const Eigen::Vector2d& q : g.origins) near = std::max(near, std::exp(-(c - q).squaredNorm() / (2.0 * sigma * sigma)));
        if (near < 0.05) continue;
      }
      for (int k = 0; k < kRooms; ++k) e[k] += static_cast<float>(g.weight * near * g.p[k]);
      wrote = true;
    }
    if (wrote) ResetRoomFromEvidence(i);
  }
}

void EnvironmentalAttributesMap::ResetRoomFromEvidence(size_t i) {
  const float* e = evidence_.data() + i * kRooms;
  const float total = Sum(e);
  float* r = room_.data() + i * kRooms;
  for (int k = 0; k < kRooms; ++k) r[k] = total > 0.0f ? e[k] / total : 0.0f;
}

void EnvironmentalAttributesMap::AddEvidence(const cv::Point& cell, const RoomVector& rooms, double weight) {
  if (!InBounds(cell)) throw Error("EAM: AddEvidence outside the map");
  const size_t i = Index(cell);
  if (!seen_[i]) {
    seen_[i] = 1;
    known_ = known_.empty() ? cv::Rect(cell.x, cell.y, 1, 1) : known_ | cv::Rect(cell.x, cell.y, 1, 1);
  }
  float* e = evidence_.data() + i * kRooms;
  for (int k = 0; k < kRooms; ++k) e[k] += static_cast<float>(weight * rooms[k]);
  ResetRoomFromEvidence(i);
}

void EnvironmentalAttributesMap::SetOccupancy(const MapFrame& occ) {
  if (known_.empty()) return;
  const cv::Rect rect = cv::Rect(known_.x - 2, known_.y - 2, known_.width + 4, known_.height + 4) & cv::Rect(0, 0, cols_, rows_);
  const int sub = std::max(1, static_cast<int>(std::lround(config_.cell / occ.resolution)));
  for (int r = rect.y; r < rect.br().y; ++r) {
    for (int c = rect.x; c < rect.br().x; ++c) {
      bool obstacle = false, free = false;
      for (int a = 0; a < sub && !obstacle; ++a) {
        for (int b = 0; b < sub; ++b) {
          const Eigen::Vector2d p = origin_ + Eigen::Vector2d(c * config_.cell + (b + 0.5) * config_.cell / sub,
                                                              r * config_.cell + (a + 0.5) * config_.cell / sub);
          const cv::Point oc = occ.ToCell(p.x(), p.y());
          if (!occ.InBounds(oc)) continue;
          const uint8_t v = occ.grid.at<uint8_t>(oc);
          const bool trail = !occ.trail.empty() && occ.trail.at<uint8_t>(oc) != 0;
          if (v == static_cast<uint8_t>(Cell::kObstacle) && !trail) {
            obstacle = true;
            break;
          }
          free = free || v == static_cast<uint8_t>(Cell::kFree) || trail;
        }
      }
      state_[static_cast<size_t>(r) * cols_ + c] = obstacle ? 2 : free ? 1 : 0;
    }
  }
  // Narrow cells (doorways, passages): obstacles on both sides along x or
  // along y within door_clearance.
  const int reach = std::max(1, static_cast<int>(std::lround(config_.door_clearance / config_.cell)));
  auto blocked = [&](int r, int c) { return r >= 0 && c >= 0 && r < rows_ && c < cols_ && state_[static_cast<size_t>(r) * cols_ + c] == 2; };
  auto hits = [&](int r, int c, int dr, int dc) {
    for (int k = 1; k <= reach; ++k) {
      if (blocked(r + k * dr, c + k * dc)) return true;
    }
    return false;
  };
  for (int r = rect.y; r < rect.br().y; ++r) {
    for (int c = rect.x; c < rect.br().x; ++c) {
      const size_t i = static_cast<size_t>(r) * cols_ + c;
      narrow_[i] = state_[i] == 1 && ((hits(r, c, 0, 1) && hits(r, c, 0, -1)) || (hits(r, c, 1, 0) && hits(r, c, -1, 0)));
    }
  }
  if (config_.regions) SplitRegions(rect);
}

void EnvironmentalAttributesMap::SplitRegions(const cv::Rect& rect) {
  // Regions: the free space split into rooms where the walls narrow it. Only
  // walls divide (WallCells on this map's own layers: seen at wall height, or
  // thin and long); furniture, thicker or lower, stands inside its room
  // (a thin long face seen from one side, or a block in a corner, counts as
  // wall there, as the inpainter's walls do). The cores (cells
  // farther than region_clearance from every wall: a doorway has none) are
  // labelled as connected parts, and every other cell takes the core it is
  // reached from first through cells that are not walls (a cell no core
  // reaches, a wall among them, takes the nearest core). Unknown cells count
  // as open (a frontier is not a wall).
  RoomTypeMap layers;  // the walls' inputs on rect
  layers.rows = rect.height, layers.cols = rect.width;
  layers.obstacle.assign(layers.size(), 0);
  layers.tall.assign(layers.size(), 0);
  for (int r = rect.y; r < rect.br().y; ++r) {
    for (int c = rect.x; c < rect.br().x; ++c) {
      const size_t i = static_cast<size_t>(r) * cols_ + c, j = static_cast<size_t>(r - rect.y) * rect.width + (c - rect.x);
      layers.obstacle[j] = state_[i] == 2;
      layers.tall[j] = tall_[i];
    }
  }
  std::vector<uint8_t> walls = WallCells(layers, config_.wall);
  const cv::Mat open = cv::Mat(rect.size(), CV_8U, walls.data()) == 0;  // 255 where not a wall
  cv::Mat clearance, labels, nearest;
  cv::distanceTransform(open, clearance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const int found = RegionCores(clearance, config_.region_clearance / config_.cell, labels);
  cv::Mat core = labels > 0;
  // The nearest core cell for every cell: distances to the zeros of the inverse, with their labels.
  cv::Mat not_core = 255 - core, dist;
  cv::distanceTransform(not_core, dist, nearest, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  // DIST_LABEL_PIXEL numbers each zero pixel in raster order; map those
  // numbers to the core's component. The same core cells, in the same order,
  // start the growth below.
  std::vector<int> component(1, 0);
  std::vector<cv::Point> queue;
  for (int r = 0; r < core.rows; ++r) {
    for (int c = 0; c < core.cols; ++c) {
      if (core.at<uint8_t>(r, c) == 0) continue;
      component.push_back(labels.at<int32_t>(r, c));
      queue.emplace_back(c, r);
    }
  }
  // The cores grown through the open cells, breadth first (4-neighbours):
  // a cell behind a wall is not reached from the core in front of it.
  cv::Mat grown = labels.clone();
  static const int dr4[4] = {-1, 1, 0, 0}, dc4[4] = {0, 0, -1, 1};
  for (size_t h = 0; h < queue.size(); ++h) {
    const cv::Point p = queue[h];
    for (int n = 0; n < 4; ++n) {
      const cv::Point q(p.x + dc4[n], p.y + dr4[n]);
      if (q.x < 0 || q.y < 0 || q.x >= rect.width || q.y >= rect.height) continue;
      if (grown.at<int32_t>(q) != 0 || open.at<uint8_t>(q) == 0) continue;
      grown.at<int32_t>(q) = grown.at<int32_t>(p);
      queue.push_back(q);
    }
  }
  region_rect_ = rect;
  region_of_cell_ = cv::Mat(rect.size(), CV_32S, cv::Scalar(0));  // a fresh buffer: a copy of the map keeps its own
  for (int r = rect.y; r < rect.br().y; ++r) {
    for (int c = rect.x; c < rect.br().x; ++c) {
      const size_t i = static_cast<size_t>(r) * cols_ + c;
      const int lr = r - rect.y, lc = c - rect.x;
      int l = 0;
      if (found > 1) {
        l = grown.at<int32_t>(lr, lc);
        if (l <= 0) {
          const int k = nearest.at<int32_t>(lr, lc);
          l = k >= 0 && k < static_cast<int>(component.size()) ? component[k] : 0;
        }
      }
      region_of_cell_.at<int32_t>(lr, lc) = l > 0 ? regions_ + l : 0;
      // Seen cells that are not walls (furniture too) are in their region.
      region_[i] = seen_[i] && !walls[static_cast<size_t>(lr) * rect.width + lc] && l > 0 ? regions_ + l : 0;
    }
  }
  regions_ += found;
}

void EnvironmentalAttributesMap::ClassifyRegions(const cv::Rect& rect, const cv::Mat& region_of_cell) {
  std::fill(region_class_.begin(), region_class_.end(), -1);
  region_rooms_.clear();
  // A region's object list is described to a classifier of objects (one of
  // pixels has no list to read: the regions keep no answer of their own, as
  // before the classifiers shared one interface).
  if (!classifier_ || classifier_->reads_pixels() || config_.region_weight <= 0.0 || rect.empty()) return;
  std::map<int, std::array<bool, kObjects>> present;
  const float floor = static_cast<float>(config_.region_min_logodds);
  for (int r = rect.y; r < rect.br().y; ++r) {
    for (int c = rect.x; c < rect.br().x; ++c) {
      const int l = region_of_cell.at<int32_t>(r - rect.y, c - rect.x);
      if (l <= 0) continue;
      const float* ob = objects_.data() + (static_cast<size_t>(r) * cols_ + c) * kObjects;
      for (int k = 0; k < kObjects; ++k) {
        if (ob[k] >= floor) present[l][k] = true;
      }
    }
  }
  std::map<int, int> index;
  for (const auto& [l, cats] : present) {
    std::vector<std::string> names;
    for (int k = 0; k < kObjects; ++k) {
      if (cats[k]) names.emplace_back(api::ObjectCategoryText(static_cast<api::ObjectCategory>(k)));
    }
    std::sort(names.begin(), names.end());
    const std::vector<double> p = Classify(names);
    RoomVector v{};
    for (int k = 0; k < kRooms; ++k) v[k] = static_cast<float>(p[k]);
    index[l] = static_cast<int>(region_rooms_.size());
    region_rooms_.push_back(v);
  }
  for (int r = rect.y; r < rect.br().y; ++r) {
    for (int c = rect.x; c < rect.br().x; ++c) {
      const size_t i = static_cast<size_t>(r) * cols_ + c;
      if (region_[i] <= 0) continue;
      const auto it = index.find(region_[i]);
      if (it != index.end()) region_class_[i] = it->second;
    }
  }
}

int EnvironmentalAttributesMap::RegionOf(const Eigen::Vector2d& p, const Eigen::Vector2d& eye) const {
  const double length = (eye - p).norm();
  const int steps = static_cast<int>(std::ceil(length / (0.5 * config_.cell)));
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Vector2d q = steps > 0 ? Eigen::Vector2d(p + (eye - p) * (static_cast<double>(k) / steps)) : p;
    const cv::Point c = ToCell(q);
    if (!InBounds(c)) return 0;
    if (region_[Index(c)] > 0) return region_[Index(c)];
    if (k * 0.5 * config_.cell > 1.0) return 0;  // no region within 1 m of the object on the camera's side
  }
  return 0;
}

void EnvironmentalAttributesMap::Propagate(int iterations) {
  if (known_.empty() || iterations <= 0) return;
  ++stats_.propagations;
  const cv::Rect rect = cv::Rect(known_.x - 1, known_.y - 1, known_.width + 2, known_.height + 2) & cv::Rect(0, 0, cols_, rows_);
  const float alpha = static_cast<float>(config_.alpha);
  const float door_weight = static_cast<float>(config_.door_weight);
  std::vector<float> next(room_.size() == 0 ? 0 : static_cast<size_t>(rect.area()) * kRooms);
  auto local = [&](int r, int c) { return (static_cast<size_t>(r - rect.y) * rect.width + (c - rect.x)) * kRooms; };
  static const int dr[8] = {-1, 1, 0, 0, -1, -1, 1, 1};
  static const int dc[8] = {0, 0, -1, 1, -1, 1, -1, 1};
  for (int it = 0; it < iterations; ++it) {
    for (int r = rect.y; r < rect.br().y; ++r) {
      for (int c = rect.x; c < rect.br().x; ++c) {
        const size_t i = static_cast<size_t>(r) * cols_ + c;
        float* out = next.data() + local(r, c);
        const float* own = room_.data() + i * kRooms;
        if (state_[i] != 1) {
          std::copy(own, own + kRooms, out);
          continue;
        }
        // A weighted mean over the cell's own evidence (weight 1 when it has
        // some) and its free neighbours (all of them count, with or without a
        // vector): mass thins out away from evidence and across doors.
        const float* d = evidence_.data() + i * kRooms;
        const float dsum = Sum(d);
        float wsum = dsum > 0.0f ? 1.0f : 0.0f;
        for (int k = 0; k < kRooms; ++k) out[k] = dsum > 0.0f ? d[k] / dsum : 0.0f;
        for (int n = 0; n < 8; ++n) {
          const int nr = r + dr[n], nc = c + dc[n];
          if (nr < rect.y || nc < rect.x || nr >= rect.br().y || nc >= rect.br().x) continue;
          const size_t j = static_cast<size_t>(nr) * cols_ + nc;
          if (state_[j] != 1) continue;
          if (n >= 4 && state_[static_cast<size_t>(r) * cols_ + nc] == 2 && state_[static_cast<size_t>(nr) * cols_ + c] == 2) continue;
          const float w = alpha / 8.0f * (narrow_[i] || narrow_[j] ? door_weight : 1.0f);
          wsum += w;
          const float* e = room_.data() + j * kRooms;
          for (int k = 0; k < kRooms; ++k) out[k] += w * e[k];
        }
        if (wsum > 0.0f) {
          for (int k = 0; k < kRooms; ++k) out[k] /= wsum;
        }
      }
    }
    for (int r = rect.y; r < rect.br().y; ++r) {
      for (int c = rect.x; c < rect.br().x; ++c) {
        const float* v = next.data() + local(r, c);
        std::copy(v, v + kRooms, room_.data() + (static_cast<size_t>(r) * cols_ + c) * kRooms);
      }
    }
  }
}

void EnvironmentalAttributesMap::Predict(const Eigen::Vector2d& robot) {
  if (!inpainter_ || known_.empty() || !oracle_.empty()) return;  // an oracle's room layer is the truth
  const auto t0 = std::chrono::steady_clock::now();
  ++stats_.predictions;
  last_predict_frame_ = stats_.frames;
  const RoomTypeMap map = Export();  // InpainterInput reads its observed types
  const PlanWindow window =
      InpainterWindow(map, robot, diffusion::kGridSize, diffusion::kCellSize, config_.window_on_robot);
  const GridGeometry geometry{origin_, config_.cell, rows_, cols_};
  const diffusion::PlanGrid observed = InpainterInput(map, window, config_.wall);
  const diffusion::RoomPrediction pred = inpainter_->Inpaint(observed);
  const std::vector<int> back = MapToWindow(geometry, window);
  for (size_t m = 0; m < back.size(); ++m) {
    const int j = back[m];
    if (j < 0 && config_.keep_beliefs) continue;  // outside this window: the last call's belief stays
    if (!seen_pred_.empty()) {
      seen_pred_floor_[m] = -1.0f;  // no answer from an inpainter that only fills
      if (j >= 0 && seen_[m] && !pred.model.empty()) {
        const float* q = pred.model.data() + static_cast<size_t>(j) * kRooms;
        std::copy(q, q + kRooms, seen_pred_.data() + m * kRooms);
        seen_pred_floor_[m] = pred.model_floor[j];
      }
    }
    if (j < 0 || seen_[m]) {
      pred_floor_[m] = -1.0f;
      continue;
    }
    const float* q = pred.at(j);
    std::copy(q, q + kRooms, pred_.data() + m * kRooms);
    pred_conf_[m] = pred.confidence[j];
    pred_floor_[m] = pred.floor.empty() ? 1.0f : pred.floor[j];
  }
  stats_.predict_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void EnvironmentalAttributesMap::SetRoomOracle(const std::function<int(const Eigen::Vector2d&)>& room_at,
                                               bool unseen_too, bool seen_too) {
  if (!unseen_too && !seen_too) throw Error("EAM: a room oracle must cover the seen cells, the unseen ones or both");
  oracle_.assign(static_cast<size_t>(rows_) * cols_, -1);
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      const int t = room_at(origin_ + Eigen::Vector2d((c + 0.5) * config_.cell, (r + 0.5) * config_.cell));
      oracle_[Index(cv::Point(c, r))] = static_cast<int8_t>(t >= 0 && t < kRooms ? t : -1);
    }
  }
  oracle_unseen_ = unseen_too;
  oracle_seen_ = seen_too;
}

bool EnvironmentalAttributesMap::predicted(const cv::Point& c) const {
  const size_t i = Index(c);
  if (!oracle_.empty()) return oracle_unseen_ && !seen_[i] && oracle_[i] >= 0;
  return !seen_[i] && pred_floor_[i] >= config_.min_floor && pred_floor_[i] > 0.0f && pred_conf_[i] >= config_.min_prediction &&
         Sum(pred_.data() + i * kRooms) > 0.0f;
}

bool EnvironmentalAttributesMap::UnseenBelief(const cv::Point& c, RoomVector* rooms, double* floor) const {
  const size_t i = Index(c);
  if (seen_[i]) return false;
  rooms->fill(0.0f);
  if (!oracle_.empty()) {  // privileged: the truth, where the oracle covers unseen cells
    if (!oracle_unseen_) return false;
    *floor = oracle_[i] >= 0 ? 1.0 : 0.0;
    if (oracle_[i] >= 0) (*rooms)[oracle_[i]] = 1.0f;
    return true;
  }
  if (pred_floor_[i] < 0.0f) return false;
  const float* q = pred_.data() + i * kRooms;
  const float sum = Sum(q);
  *floor = sum > 0.0f ? std::clamp(static_cast<double>(pred_floor_[i]), 0.0, 1.0) : 0.0;
  if (sum > 0.0f) {
    for (int k = 0; k < kRooms; ++k) (*rooms)[k] = q[k] / sum;
  }
  return true;
}

double EnvironmentalAttributesMap::ObjectProbability(const cv::Point& c, api::ObjectCategory k) const {
  const double prior = std::log(config_.object_prior / (1.0 - config_.object_prior));
  const double l = prior + objects_[Index(c) * kObjects + static_cast<int>(k)];
  return 1.0 / (1.0 + std::exp(-l));
}

const float* EnvironmentalAttributesMap::SeenAnswer(size_t i) const {
  if (seen_pred_floor_.empty() || !seen_[i] || seen_pred_floor_[i] < 0.0f) return nullptr;
  const float* q = seen_pred_.data() + i * kRooms;
  return Sum(q) > 0.0f ? q : nullptr;
}

bool EnvironmentalAttributesMap::ObservedRooms(size_t i, float* out, bool model) const {
  const float* own = room_.data() + i * kRooms;
  const float total = Sum(own);
  const int rc = seen_[i] ? region_class_[i] : -1;
  const float* answer = model ? SeenAnswer(i) : nullptr;
  if (total <= 0.0f && rc < 0) {
    if (!answer || seen_pred_floor_[i] < config_.min_floor) return false;
    std::copy(answer, answer + kRooms, out);
    return true;
  }
  const float w = static_cast<float>(config_.region_weight);
  float sum = 0.0f;
  for (int k = 0; k < kRooms; ++k) {
    out[k] = (total > 0.0f ? own[k] / total : 0.0f) + (rc >= 0 ? w * region_rooms_[rc][k] : 0.0f);
    sum += out[k];
  }
  for (int k = 0; k < kRooms; ++k) out[k] /= sum;
  if (answer) {
    const float a = static_cast<float>(config_.seen_prediction);
    for (int k = 0; k < kRooms; ++k) out[k] = (1.0f - a) * out[k] + a * answer[k];
  }
  return true;
}

RoomVector EnvironmentalAttributesMap::Rooms(const cv::Point& c) const {
  RoomVector v{};
  const size_t i = Index(c);
  if (!oracle_.empty() && (!seen_[i] || oracle_seen_)) {  // privileged: the truth where the oracle gives it
    if (oracle_[i] >= 0 && (seen_[i] || oracle_unseen_)) v[oracle_[i]] = 1.0f;
    return v;
  }
  if (ObservedRooms(i, v.data())) {
    // observed (with its region's answer)
  } else if (predicted(c)) {
    std::copy(pred_.data() + i * kRooms, pred_.data() + (i + 1) * kRooms, v.begin());
  }
  return v;
}

int EnvironmentalAttributesMap::RoomType(const cv::Point& c) const {
  const RoomVector v = Rooms(c);
  return Argmax(v.data());
}

RoomVector EnvironmentalAttributesMap::FrontierRooms(const Frontier& frontier, const MapFrame& frame,
                                                     double radius) const {
  RoomVector mean{};
  const int rad = static_cast<int>(std::ceil(radius / config_.cell));
  std::vector<size_t> cells;
  std::vector<cv::Point> centres;
  const size_t step = std::max<size_t>(1, frontier.cells.size() / 16);
  for (size_t k = 0; k < frontier.cells.size(); k += step) centres.push_back(ToCell(frame.Center(frontier.cells[k])));
  if (centres.empty()) centres.push_back(ToCell(frontier.centroid));
  for (const cv::Point& c0 : centres) {
    for (int dy = -rad; dy <= rad; ++dy) {
      for (int dx = -rad; dx <= rad; ++dx) {
        if (dx * dx + dy * dy > rad * rad) continue;
        const cv::Point c(c0.x + dx, c0.y + dy);
        if (InBounds(c)) cells.push_back(Index(c));
      }
    }
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  int n = 0;
  for (size_t i : cells) {
    const RoomVector v = Rooms(cv::Point(static_cast<int>(i % cols_), static_cast<int>(i / cols_)));
    if (Sum(v.data()) <= 0.0f) continue;
    for (int k = 0; k < kRooms; ++k) mean[k] += v[k];
    ++n;
  }
  if (n > 0) {
    for (float& x : mean) x /= static_cast<float>(n);
  }
  return mean;
}

void EnvironmentalAttributesMap::SetFrontiers(const std::vector<Frontier>& frontiers, const MapFrame& frame) {
  frontiers_.clear();
  for (const Frontier& f : frontiers) {
    const RoomVector v = FrontierRooms(f, frame);
    RoomTypeMap::FrontierMark m;
    m.centroid = f.centroid;
    m.room = Argmax(v.data());
    if (m.room >= 0) m.confidence = v[m.room];
    frontiers_.push_back(m);
  }
}

RoomTypeMap EnvironmentalAttributesMap::Export() const {
  RoomTypeMap m;
  m.rows = rows_;
  m.cols = cols_;
  m.origin = origin_;
  m.cell = config_.cell;
  const size_t n = static_cast<size_t>(rows_) * cols_;
  m.type.assign(n, -1);
  if (!seen_pred_.empty() && oracle_.empty()) m.observed_type.assign(n, -1);
  m.observed.assign(seen_.begin(), seen_.end());
  m.predicted.assign(n, 0);
  m.confidence.assign(n, 0.0f);
  m.object.assign(n, -1);
  m.obstacle.assign(n, 0);
  for (size_t i = 0; i < n; ++i) m.obstacle[i] = state_[i] == 2;
  m.tall = tall_;
  m.frontiers = frontiers_;
  const float half = static_cast<float>(-std::log(config_.object_prior / (1.0 - config_.object_prior)));  // log-odds of p = 0.5
  for (size_t i = 0; i < n; ++i) {
    const float* ob = objects_.data() + i * kObjects;
    const int k = static_cast<int>(std::max_element(ob, ob + kObjects) - ob);
    if (ob[k] >= half) m.object[i] = static_cast<int8_t>(k);
    const cv::Point c(static_cast<int>(i % cols_), static_cast<int>(i / cols_));
    if (!oracle_.empty() && (!seen_[i] || oracle_seen_)) {  // privileged: the truth on the cells the oracle covers
      if (oracle_[i] >= 0 && (seen_[i] || oracle_unseen_)) {
        m.type[i] = oracle_[i];
        m.predicted[i] = !seen_[i];
        m.confidence[i] = 1.0f;
      }
    } else if (seen_[i]) {
      RoomVector v{};
      if (ObservedRooms(i, v.data())) {
        const int t = Argmax(v.data());
        m.type[i] = static_cast<int8_t>(t);
        m.confidence[i] = v[t];
      }
      if (!m.observed_type.empty()) {  // without an answer the observed type is the type
        m.observed_type[i] = !SeenAnswer(i)                             ? m.type[i]
                             : ObservedRooms(i, v.data(), /*model=*/false) ? static_cast<int8_t>(Argmax(v.data()))
                                                                           : int8_t{-1};
      }
    } else if (predicted(c)) {
      const float* v = pred_.data() + i * kRooms;
      const int t = Argmax(v);
      m.type[i] = static_cast<int8_t>(t);
      m.predicted[i] = t >= 0;
      if (t >= 0) m.confidence[i] = pred_conf_[i];
    }
  }
  return m;
}

}  // namespace zsn::agent::eam
