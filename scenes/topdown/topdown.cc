#include "scenes/topdown/topdown.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "scenes/layout/file_io.h"
#include "core/error.h"

namespace zsn::scenes {
namespace {

constexpr int kShift = 4;

struct Mapper {
  Vec2 lo;
  double scale;
  int height;
  cv::Point2d operator()(const Vec2& p) const {
    return {(p.x() - lo.x()) * scale, height - (p.y() - lo.y()) * scale};
  }
  cv::Point Fixed(const Vec2& p) const {
    const cv::Point2d q = (*this)(p);
    return cv::Point(cvRound(q.x * (1 << kShift)), cvRound(q.y * (1 << kShift)));
  }
};

Mapper MakeMapper(const Layout& layout, const TopDownOptions& o, int* width) {
  auto [lo, hi] = Bounds(layout);
  lo -= Vec2(o.margin, o.margin);
  hi += Vec2(o.margin, o.margin);
  Mapper m{lo, o.pixels_per_metre, static_cast<int>(std::ceil((hi.y() - lo.y()) * o.pixels_per_metre))};
  if (width) *width = static_cast<int>(std::ceil((hi.x() - lo.x()) * o.pixels_per_metre));
  return m;
}

void Label(cv::Mat& img, const std::string& text, cv::Point2d at, double size, const cv::Scalar& colour) {
  int base = 0;
  const cv::Size s = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, size, 1, &base);
  const cv::Point p(cvRound(at.x - s.width / 2.0), cvRound(at.y + s.height / 2.0));
  cv::putText(img, text, p, cv::FONT_HERSHEY_SIMPLEX, size, cv::Scalar(255, 255, 255), 3, cv::LINE_AA);
  cv::putText(img, text, p, cv::FONT_HERSHEY_SIMPLEX, size, colour, 1, cv::LINE_AA);
}

}  // namespace

cv::Scalar RoomColour(api::RoomType type) {
  using R = api::RoomType;
  switch (type) {  // BGR, light tones
    case R::kBedroom: return {230, 190, 160};
    case R::kBathroom: return {240, 225, 140};
    case R::kToilet: return {220, 240, 150};
    case R::kKitchen: return {140, 200, 250};
    case R::kLivingRoom: return {150, 230, 170};
    case R::kDiningRoom: return {160, 170, 245};
    case R::kHallway: return {215, 215, 215};
    case R::kOffice: return {200, 160, 210};
    case R::kCloset: return {175, 195, 200};
    case R::kLaundry: return {240, 200, 230};
    case R::kEntryway: return {120, 230, 240};
    case R::kBalcony: return {190, 235, 205};
    case R::kStairs: return {165, 165, 165};
    case R::kGarage: return {185, 185, 150};
    default: return {200, 220, 220};
  }
}

cv::Point2d TopDownPixel(const Layout& layout, const TopDownOptions& options, const Vec2& p) {
  return MakeMapper(layout, options, nullptr)(p);
}

cv::Mat DrawTopDown(const Layout& layout, const TopDownOptions& o) {
  int width = 0;
  const Mapper m = MakeMapper(layout, o, &width);
  const int legend_w = o.legend ? 150 : 0;
  cv::Mat img(std::max(m.height, o.legend ? 20 * api::kNumRoomTypes + 20 : 0), width + legend_w, CV_8UC3,
              cv::Scalar(255, 255, 255));
  const double s = o.pixels_per_metre;
  for (const Room& r : layout.rooms) {
    std::vector<cv::Point> poly;
    for (const Vec2& p : r.polygon) poly.push_back(m.Fixed(p));
    cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, RoomColour(r.type), cv::LINE_AA, kShift);
  }
  for (const Wall& w : layout.walls) {
    cv::line(img, m.Fixed(w.a), m.Fixed(w.b), cv::Scalar(40, 40, 40), std::max(1, cvRound(w.thickness * s)),
             cv::LINE_AA, kShift);
  }
  for (const Opening& w : layout.windows) {
    cv::line(img, m.Fixed(w.a), m.Fixed(w.b), cv::Scalar(230, 160, 60), std::max(2, cvRound(0.08 * s)),
             cv::LINE_AA, kShift);
  }
  for (size_t i = 0; i < layout.doors.size(); ++i) {
    const Opening& d = layout.doors[i];
    double t = 0.12;
    if (d.wall >= 0 && d.wall < static_cast<int>(layout.walls.size())) t = layout.walls[d.wall].thickness;
    const bool front = static_cast<int>(i) == layout.exterior_door;
    if (d.wall < 0 && !d.exterior) {
      // An opening without a wall (open plan): a dashed hint only.
      cv::line(img, m.Fixed(d.a), m.Fixed(d.b), cv::Scalar(150, 150, 150), 1, cv::LINE_AA, kShift);
      continue;
    }
    const cv::Scalar colour = front ? cv::Scalar(40, 40, 230) : cv::Scalar(60, 140, 200);
    const Vec2 dir = (d.b - d.a).normalized();
    const Vec2 a = d.a + 0.02 * dir, b = d.b - 0.02 * dir;
    cv::line(img, m.Fixed(a), m.Fixed(b), cv::Scalar(255, 255, 255), std::max(1, cvRound((t + 0.02) * s)),
             cv::LINE_8, kShift);
    cv::line(img, m.Fixed(a), m.Fixed(b), colour, std::max(2, cvRound(0.05 * s)), cv::LINE_AA, kShift);
  }
  for (const ObjectInstance& obj : layout.objects) {
    std::vector<cv::Point> poly;
    for (const Vec2& p : Footprint(obj)) poly.push_back(m.Fixed(p));
    const bool on_wall = obj.placement == Placement::kOnWall;
    const cv::Scalar fill = on_wall ? cv::Scalar(120, 120, 200) : cv::Scalar(95, 120, 150);
    if (!on_wall) cv::fillConvexPoly(img, poly, fill * 0.6 + cv::Scalar(255, 255, 255) * 0.4, cv::LINE_AA, kShift);
    cv::polylines(img, std::vector<std::vector<cv::Point>>{poly}, true, fill, 1, cv::LINE_AA, kShift);
  }
  if (o.labels) {
    for (const ObjectInstance& obj : layout.objects) {
      if (obj.placement == Placement::kOnWall) continue;
      Label(img, std::string(api::ObjectCategoryName(obj.category)), m(obj.position.head<2>()), 0.3,
            cv::Scalar(30, 30, 30));
    }
    for (const Room& r : layout.rooms) {
      cv::Point2d c = m(Centroid(r.polygon));
      c.y -= 10;
      Label(img, std::string(api::RoomTypeName(r.type)), c, 0.42, cv::Scalar(0, 0, 0));
    }
  }
  if (o.legend) {
    const int x0 = width + 8;
    for (int i = 0; i < api::kNumRoomTypes; ++i) {
      const auto t = static_cast<api::RoomType>(i);
      const int y = 12 + 20 * i;
      cv::rectangle(img, cv::Rect(x0, y, 14, 14), RoomColour(t), cv::FILLED);
      cv::rectangle(img, cv::Rect(x0, y, 14, 14), cv::Scalar(80, 80, 80), 1);
      cv::putText(img, std::string(api::RoomTypeName(t)), cv::Point(x0 + 20, y + 12), cv::FONT_HERSHEY_SIMPLEX,
                  0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
    const int y = 12 + 20 * api::kNumRoomTypes;
    cv::line(img, cv::Point(x0, y + 7), cv::Point(x0 + 14, y + 7), cv::Scalar(40, 40, 230), 3);
    cv::putText(img, "front door", cv::Point(x0 + 20, y + 12), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
  }
  return img;
}

void WriteTopDown(const std::string& path, const Layout& layout, const TopDownOptions& options) {
  std::vector<uint8_t> png;
  if (!cv::imencode(".png", DrawTopDown(layout, options), png)) throw IoError(path + ": PNG encoding failed");
  WriteFileAtomic(path, std::string(png.begin(), png.end()));
}

}  // namespace zsn::scenes
