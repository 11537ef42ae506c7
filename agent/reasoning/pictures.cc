#include "agent/reasoning/pictures.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/palette.h"

namespace zsn::agent::reasoning {
namespace {

// The cells drawn: the observed part (and what the candidates need) plus a margin.
cv::Rect Bounds(const RoomTypeMap& m, const std::vector<Candidate>& marks, const api::Pose& robot, int margin) {
  int x0 = m.cols, y0 = m.rows, x1 = -1, y1 = -1;
  auto add = [&](int x, int y) {
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  };
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) {
      if (m.observed[static_cast<size_t>(r) * m.cols + c] || m.type[static_cast<size_t>(r) * m.cols + c] >= 0) add(c, r);
    }
  }
  auto add_point = [&](const Eigen::Vector2d& p) {
    add(static_cast<int>(std::floor((p.x() - m.origin.x()) / m.cell)), static_cast<int>(std::floor((p.y() - m.origin.y()) / m.cell)));
  };
  add_point({robot.x, robot.y});
  for (const Candidate& k : marks) add_point(k.position);
  cv::Rect b(x0 - margin, y0 - margin, x1 - x0 + 1 + 2 * margin, y1 - y0 + 1 + 2 * margin);
  return b & cv::Rect(0, 0, m.cols, m.rows);
}

struct Canvas {
  cv::Mat img;
  cv::Rect cells;
  int s = 4;
  const RoomTypeMap* map = nullptr;
  // y grows upward in the plan frame: the picture's top row is the highest y.
  cv::Point Pixel(const Eigen::Vector2d& p) const {
    const double cx = (p.x() - map->origin.x()) / map->cell - cells.x;
    const double cy = (p.y() - map->origin.y()) / map->cell - cells.y;
    return {static_cast<int>(std::lround(cx * s)), static_cast<int>(std::lround((cells.height - cy) * s))};
  }
};

Canvas PaintMap(const RoomTypeMap& m, const std::vector<Candidate>& marks, const api::Pose& robot, const PictureOptions& o,
                double dim, std::set<int>* types) {
  if (m.rows <= 0 || m.cols <= 0 || m.type.size() != m.size()) throw Error("picture: an empty or malformed room-type map");
  Canvas c;
  c.s = std::max(1, o.pixels_per_cell);
  c.map = &m;
  c.cells = Bounds(m, marks, robot, o.margin_cells);
  c.img = cv::Mat(c.cells.height * c.s, c.cells.width * c.s, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int r = c.cells.y; r < c.cells.br().y; ++r) {
    for (int col = c.cells.x; col < c.cells.br().x; ++col) {
      const size_t i = static_cast<size_t>(r) * m.cols + col;
      cv::Scalar colour(0, 0, 0);
      const int t = m.type[i];
      if (!m.obstacle.empty() && m.obstacle[i]) {
        colour = cv::Scalar(60, 60, 60);
      } else if (t >= 0) {
        colour = api::RoomTypeColour(t);
        if (m.predicted[i]) colour = 0.5 * colour + cv::Scalar(40, 40, 40);
        types->insert(t);
      } else if (m.observed[i]) {
        colour = cv::Scalar(170, 170, 170);
      }
      colour *= dim;
      const int px = (col - c.cells.x) * c.s, py = (c.cells.height - 1 - (r - c.cells.y)) * c.s;
      cv::rectangle(c.img, cv::Rect(px, py, c.s, c.s), colour, cv::FILLED);
    }
  }
  // The robot: a white arrow along its heading.
  const cv::Point p = c.Pixel({robot.x, robot.y});
  const cv::Point tip = c.Pixel({robot.x + 0.8 * std::cos(robot.yaw), robot.y + 0.8 * std::sin(robot.yaw)});
  cv::circle(c.img, p, 2 * c.s, cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA);
  cv::arrowedLine(c.img, p, tip, cv::Scalar(255, 255, 255), 2, cv::LINE_AA, 0, 0.4);
  return c;
}

void Number(cv::Mat& img, const cv::Point& at, int n, const cv::Scalar& fill) {
  const std::string text = std::to_string(n);
  cv::circle(img, at, 9, fill, cv::FILLED, cv::LINE_AA);
  cv::circle(img, at, 9, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  int base = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.4, 1, &base);
  cv::putText(img, text, at + cv::Point(-size.width / 2, size.height / 2), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

// A legend band on the right: one swatch and name per room type shown.
cv::Mat WithLegend(const cv::Mat& img, const std::set<int>& types) {
  const int row = 18, width = 130;
  cv::Mat out(std::max(img.rows, row * static_cast<int>(types.size()) + 8), img.cols + width, CV_8UC3, cv::Scalar(255, 255, 255));
  img.copyTo(out(cv::Rect(0, 0, img.cols, img.rows)));
  int y = 6;
  for (int t : types) {
    cv::rectangle(out, cv::Rect(img.cols + 6, y, 12, 12), api::RoomTypeColour(t), cv::FILLED);
    cv::putText(out, std::string(api::RoomTypeText(static_cast<api::RoomType>(t))), cv::Point(img.cols + 24, y + 11),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    y += row;
  }
  return out;
}

}  // namespace

cv::Mat PaintEamPicture(const RoomTypeMap& map, const std::vector<Candidate>& frontiers, const api::Pose& robot,
                        const PictureOptions& options) {
  std::set<int> types;
  Canvas c = PaintMap(map, frontiers, robot, options, 1.0, &types);
  for (const Candidate& f : frontiers) Number(c.img, c.Pixel(f.position), f.id, cv::Scalar(0, 230, 255));
  return WithLegend(c.img, types);
}

cv::Mat PaintObjectPicture(const RoomTypeMap& map, const std::vector<Candidate>& objects, const api::Pose& robot,
                           const PictureOptions& options) {
  std::set<int> types;
  Canvas c = PaintMap(map, objects, robot, options, 0.6, &types);
  for (const Candidate& k : objects) {
    const cv::Point at = c.Pixel(k.position);
    Number(c.img, at, k.id, cv::Scalar(80, 255, 80));
    if (!k.objects.empty()) {
      cv::putText(c.img, std::string(api::ObjectCategoryText(k.objects[0])), at + cv::Point(11, 4),
                  cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
  }
  return WithLegend(c.img, types);
}

std::vector<unsigned char> EncodePng(const cv::Mat& bgr) {
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", bgr, png)) throw Error("picture: PNG encoding failed");
  return png;
}

}  // namespace zsn::agent::reasoning
