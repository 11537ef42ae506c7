// A top-down picture of a layout that a person can check at a glance: rooms
// filled by type (with their names), walls, doors (the front door in red),
// windows, and furniture footprints labelled with their categories.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "scenes/layout/layout.h"

namespace zsn::scenes {

struct TopDownOptions {
  double pixels_per_metre = 40.0;
  double margin = 0.6;  // metres
  bool labels = true;   // room and furniture names
  bool legend = true;
};

// BGR colour of a room type, the same in every picture.
cv::Scalar RoomColour(api::RoomType type);

cv::Mat DrawTopDown(const Layout& layout, const TopDownOptions& options = {});
// PNG, written atomically.
void WriteTopDown(const std::string& path, const Layout& layout, const TopDownOptions& options = {});

// Pixel of a plan point in a picture drawn with `options` (for overlays: paths, starts).
cv::Point2d TopDownPixel(const Layout& layout, const TopDownOptions& options, const Vec2& p);

}  // namespace zsn::scenes
