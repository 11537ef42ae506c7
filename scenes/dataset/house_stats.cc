#include "scenes/dataset/house_stats.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "scenes/furnish/furnisher.h"
#include "scenes/grid/floor_grid.h"
#include "scenes/layout/file_io.h"
#include "scenes/procgen/house_generator.h"

namespace zsn::scenes {

double LongestObjectGeodesic(const Layout& layout, double robot_radius) {
  const FloorGrid grid = FloorGrid::Rasterize(layout);
  const cv::Mat nav = grid.Navigable(robot_radius);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(nav, labels, stats, centroids, 8, CV_32S);
  int main = 0;
  for (int l = 1; l < n; ++l) {
    if (main == 0 || stats.at<int>(l, cv::CC_STAT_AREA) > stats.at<int>(main, cv::CC_STAT_AREA)) main = l;
  }
  if (main == 0) return 0.0;
  const cv::Mat main_part = labels == main;
  const GridSpec& g = grid.spec();
  double longest = 0.0;
  for (api::ObjectCategory target : api::Hm3dTargets()) {
    // Sources: main-part cells within 1 m of any instance's footprint.
    cv::Mat near = cv::Mat::zeros(g.rows, g.cols, CV_8U);
    bool any = false;
    for (const ObjectInstance& o : layout.objects) {
      if (o.category != target) continue;
      ObjectInstance grown = o;
      grown.size.x() += 2.0;
      grown.size.y() += 2.0;
      std::vector<cv::Point> pts;
      for (const Vec2& p : Footprint(grown)) {
        pts.emplace_back(cvRound((p.x() - g.origin.x()) / g.cell - 0.5), cvRound((p.y() - g.origin.y()) / g.cell - 0.5));
      }
      cv::fillConvexPoly(near, pts, cv::Scalar(255));
      any = true;
    }
    if (!any) continue;
    near &= main_part;
    std::vector<cv::Point> sources;
    cv::findNonZero(near, sources);
    if (sources.empty()) continue;
    const cv::Mat d = api::AnyAngleDistances(main_part, sources, g.cell);  // as walked, like d0
    double lo, hi;
    cv::Mat finite = d < std::numeric_limits<float>::infinity();
    cv::minMaxLoc(d, &lo, &hi, nullptr, nullptr, finite);
    longest = std::max(longest, hi);
  }
  return longest;
}

std::string ProcgenReport(const ProcgenReportArgs& a) {
  std::ostringstream csv;
  csv << "seed,rooms,area_m2,objects,kitchen_next_to_dining,bathroom_from_each_bedroom,hallways_join_zones,"
         "one_exterior_door,every_room_reachable,longest_object_geodesic_m\n";
  std::map<int, int> rooms_hist;
  std::vector<double> areas, geodesics;
  std::map<api::ObjectCategory, int> with_target;
  int kd = 0, kd_n = 0, bath = 0, hall = 0, hall_n = 0, front = 0, reach = 0, long_range = 0, hm3d_all = 0;
  for (int i = 0; i < a.count; ++i) {
    const uint64_t seed = a.seed + static_cast<uint64_t>(i);
    Layout l = GenerateHouse(seed);
    Furnish(l, seed ^ 0x9e3779b97f4a7c15ULL);
    const HouseRules r = CheckHouseRules(l);
    const double geo = LongestObjectGeodesic(l);
    ++rooms_hist[static_cast<int>(l.rooms.size())];
    areas.push_back(FloorArea(l));
    geodesics.push_back(geo);
    if (r.has_dining) {
      ++kd_n;
      kd += r.kitchen_next_to_dining;
    }
    if (r.has_hallway) {
      ++hall_n;
      hall += r.hallways_join_zones;
    }
    bath += r.bathroom_from_each_bedroom;
    front += r.one_exterior_door;
    reach += r.every_room_reachable;
    long_range += geo > 15.0;
    bool all_targets = true;
    for (api::ObjectCategory t : api::Hm3dTargets()) {
      const bool has = std::any_of(l.objects.begin(), l.objects.end(), [&](const ObjectInstance& o) { return o.category == t; });
      with_target[t] += has;
      all_targets &= has;
    }
    hm3d_all += all_targets;
    csv << seed << ',' << l.rooms.size() << ',' << FloorArea(l) << ',' << l.objects.size() << ','
        << (r.has_dining ? (r.kitchen_next_to_dining ? "1" : "0") : "") << ',' << r.bathroom_from_each_bedroom << ','
        << (r.has_hallway ? (r.hallways_join_zones ? "1" : "0") : "") << ',' << r.one_exterior_door << ','
        << r.every_room_reachable << ',' << geo << '\n';
  }
  if (!a.csv.empty()) WriteFileAtomic(a.csv, csv.str());
  auto pct = [](int k, int n) { return n ? 100.0 * k / n : 0.0; };
  auto quant = [](std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[static_cast<size_t>(q * (v.size() - 1))];
  };
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(1);
  out << a.count << " procedural houses (seeds " << a.seed << ".." << a.seed + a.count - 1 << "), furnished\n";
  out << "rooms per house:";
  for (const auto& [k, v] : rooms_hist) out << ' ' << k << ':' << v;
  out << "\nfloor area m2: min " << quant(areas, 0) << ", p10 " << quant(areas, 0.1) << ", median "
      << quant(areas, 0.5) << ", p90 " << quant(areas, 0.9) << ", max " << quant(areas, 1) << '\n';
  out << "rules: kitchen next to dining " << pct(kd, kd_n) << "% (of " << kd_n << " with a dining room), "
      << "bathroom from each bedroom " << pct(bath, a.count) << "%, hallways join zones " << pct(hall, hall_n)
      << "% (of " << hall_n << " with a hallway), one exterior door " << pct(front, a.count)
      << "%, every room reachable (robot r=0.18 m) " << pct(reach, a.count) << "%\n";
  out << "houses holding each HM3D target:";
  for (api::ObjectCategory t : api::Hm3dTargets()) out << ' ' << api::ObjectCategoryName(t) << ' ' << pct(with_target[t], a.count) << '%';
  out << "; all six " << pct(hm3d_all, a.count) << "%\n";
  out << "longest start-to-object geodesic m: median " << quant(geodesics, 0.5) << ", p90 " << quant(geodesics, 0.9)
      << "; houses over 15 m: " << pct(long_range, a.count) << "%\n";
  return out.str();
}

}  // namespace zsn::scenes
