// Ground truth for navigation metrics, from the scene geometry: the floor and
// obstacle rasters (5 cm cells), the navigable cells of a disc robot, goal view
// points per object (navigable cells within 1 m of its footprint from which it
// can be seen) and multi-source geodesic distance fields per category, plus the
// ground-truth room-type raster on the same grid (for SUC and EPP).
#pragma once

#include <map>
#include <mutex>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "scenes/grid/floor_grid.h"
#include "scenes/layout/layout.h"
#include "scenes/mesh/house_mesh.h"
#include "sim/api/types.h"

namespace zsn::sim {

struct NavConfig {
  double cell = 0.05;
  double robot_radius = 0.18;
  double robot_height = 0.88;
  double camera_height = 0.88;
  double view_point_radius = 1.0;  // metres from the object's footprint
};

class NavGrid {
 public:
  // Throws zsn::Error for a mesh without floor parts.
  static NavGrid Build(const scenes::Layout& layout, const scenes::HouseMesh& mesh, const NavConfig& config = {});

  const scenes::GridSpec& spec() const { return spec_; }
  const NavConfig& config() const { return config_; }
  const cv::Mat& floor() const { return floor_; }          // CV_8U 255: floor under the cell
  const cv::Mat& obstacle() const { return obstacle_; }    // CV_8U 255: something the robot's body meets
  const cv::Mat& navigable() const { return navigable_; }  // CV_8U 255: the robot's centre may be here
  const cv::Mat& room_type() const { return room_type_; }  // CV_32S: api::RoomType, -1 outside rooms
  bool Navigable(double x, double y) const;

  // View points of one object instance (cells), empty if it cannot be seen.
  const std::vector<cv::Point>& ViewPoints(int instance_id) const;
  // Geodesic distance (metres, CV_32F, +inf unreachable) to the nearest view
  // point of any instance of the category, as the robot walks it: any-angle
  // shortest paths over the navigable cells (api::AnyAngleDistances), not
  // 8-connected steps; computed once and cached.
  const cv::Mat& GeodesicField(api::ObjectCategory category) const;
  // Geodesic distance from a point to the category's nearest view point; a
  // point just off the navigable cells is snapped to the nearest one within
  // 0.3 m (the snap added); +inf further off.
  double GeodesicToCategory(double x, double y, api::ObjectCategory category) const;
  // Instance ids per category, from the layout.
  std::vector<int> Instances(api::ObjectCategory category) const;

 private:
  scenes::GridSpec spec_;
  NavConfig config_;
  cv::Mat floor_, obstacle_, tall_, navigable_, room_type_;
  std::map<int, std::vector<cv::Point>> view_points_;
  std::map<int, api::ObjectCategory> category_of_;
  mutable std::shared_ptr<std::map<api::ObjectCategory, cv::Mat>> fields_;
  mutable std::shared_ptr<std::mutex> fields_mutex_;
};

}  // namespace zsn::sim
