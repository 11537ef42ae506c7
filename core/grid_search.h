// Searches on 2D occupancy-style rasters, shared by the house library
// (scenes/grid: reachability, house statistics), the simulator's ground truth
// (sim/nav: geodesic fields) and the agent (agent/mapping, agent/planning: its
// own map). One implementation of each:
//   - GeodesicDistances: multi-source 8-connected Dijkstra in metres over a
//     passable mask; a diagonal step may not cut a blocked corner;
//   - WeightedDistances: the same with a per-cell step-cost multiplier (>= 1),
//     a work cap, and the parent of every reached cell, so a shortest path can
//     be read back (PathTo);
//   - AnyAngleDistances: multi-source shortest path lengths in metres where a
//     path may run at any angle between cell centres (Lazy Theta*: a cell's
//     path is a straight segment from the farthest ancestor it can see), for
//     the ground truth's d0, DTG and SoftSPL: the 8-connected lengths
//     overestimate a straight run by up to 8.2% depending on its heading;
//   - NearestPassable: the passable cell nearest a point, within a radius.
// Every result depends only on the inputs (ties broken by cell index), never on
// time: the work cap counts cells settled.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace zsn::api {

// CV_32F, metres, +inf where unreachable. `mask`: CV_8U, nonzero = passable.
// The cells of a grid over `width` x `height` metres at `cell` metres
// (rounded up): a FormatError naming `what` when a side passes kMaxGridSpan
// metres or the grid kMaxGridCells cells, or a size is not finite (the
// coordinates of a bad file), before any memory is taken.
constexpr double kMaxGridSpan = 500.0;
constexpr double kMaxGridCells = 1e8;
cv::Size GridCells(double width, double height, double cell, const std::string& what);

cv::Mat GeodesicDistances(const cv::Mat& mask, const std::vector<cv::Point>& sources, double cell);

struct DistanceField {
  cv::Mat cost;    // CV_32F: weighted path cost in metres, +inf unreached
  cv::Mat parent;  // CV_32S: index (row * cols + col) of the previous cell, -1 at sources and unreached
  size_t settled = 0;        // cells taken off the queue
  bool capped = false;       // the work cap ended the search before the queue emptied
  // The cells from the nearest source to `goal`, source first; empty when unreached.
  std::vector<cv::Point> PathTo(const cv::Point& goal) const;
  bool Reached(const cv::Point& c) const {
    return c.x >= 0 && c.y >= 0 && c.x < cost.cols && c.y < cost.rows &&
           cost.at<float>(c) < std::numeric_limits<float>::infinity();
  }
};

// CV_32F, metres, +inf where unreachable: the length of a shortest path from
// the nearest source made of straight segments between the centres of passable
// cells, each segment in LineOfSight. Exact (to float rounding) wherever a
// source is in sight; around corners and through doors within about a cell of
// the shortest polyline (Nash, Koenig and Tovey's Lazy Theta*, h = 0).
cv::Mat AnyAngleDistances(const cv::Mat& mask, const std::vector<cv::Point>& sources, double cell);

// `weight`: CV_32F multiplier of each step's length by the cost of the cell
// stepped into (empty: all 1). `max_settled`: at most this many cells settled
// (0: no cap).
DistanceField WeightedDistances(const cv::Mat& mask, const std::vector<cv::Point>& sources, double cell,
                                const cv::Mat& weight = cv::Mat(), size_t max_settled = 0);

// The passable cell nearest `c` (Euclidean, ties to the lower row, then column)
// within `radius` cells; `c` itself when passable; nullopt when none.
std::optional<cv::Point> NearestPassable(const cv::Mat& mask, const cv::Point& c, int radius);

// True when every cell the segment a-b passes through (a supercover line) is passable.
bool LineOfSight(const cv::Mat& mask, const cv::Point& a, const cv::Point& b);

}  // namespace zsn::api
