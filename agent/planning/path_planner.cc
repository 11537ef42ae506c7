#include "agent/planning/path_planner.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/config.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <memory>

namespace zsn::agent {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// Uniform samples over the traversable cells only (a point anywhere inside a
// random traversable cell): on a 48 m map of which a house's explored part is a
// small share, uniform samples over the whole square would nearly all be
// invalid and long paths through several doors would not be found in time.
class TraversableSampler : public ob::RealVectorStateSampler {
 public:
  TraversableSampler(const ob::StateSpace* space, std::uint_fast32_t seed,
                     std::shared_ptr<const std::vector<cv::Point>> cells, Eigen::Vector2d origin, double resolution)
      : ob::RealVectorStateSampler(space), cells_(std::move(cells)), origin_(origin), resolution_(resolution) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* state) override {
    const cv::Point& c = (*cells_)[rng_.uniformInt(0, static_cast<int>(cells_->size()) - 1)];
    auto* v = state->as<ob::RealVectorStateSpace::StateType>();
    v->values[0] = origin_.x() + (c.x + rng_.uniformReal(0.0, 1.0)) * resolution_;
    v->values[1] = origin_.y() + (c.y + rng_.uniformReal(0.0, 1.0)) * resolution_;
  }

 private:
  std::shared_ptr<const std::vector<cv::Point>> cells_;
  Eigen::Vector2d origin_;
  double resolution_;
};

class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : og::RRTConnect(si) {
    rng_.setLocalSeed(seed);
    setNearestNeighbors<ompl::NearestNeighborsLinear>();  // GNAT draws random pivots
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

struct Silence {
  Silence() { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }
};

}  // namespace

PlanResult PlanPath(const cv::Mat& traversable, const Eigen::Vector2d& origin, const Eigen::Vector2d& start,
                    const Eigen::Vector2d& goal, uint64_t seed, const PlannerConfig& config) {
  static const Silence silence;
  PlanResult result;
  const double r = config.resolution;
  auto valid_at = [&](double x, double y) {
    const int cx = static_cast<int>(std::floor((x - origin.x()) / r));
    const int cy = static_cast<int>(std::floor((y - origin.y()) / r));
    return cx >= 0 && cy >= 0 && cx < traversable.cols && cy < traversable.rows && traversable.at<uint8_t>(cy, cx);
  };
  if (!valid_at(start.x(), start.y())) {
    result.reason = "the start is not traversable on the map";
    return result;
  }
  if (!valid_at(goal.x(), goal.y())) {
    result.reason = "the goal is not traversable on the map";
    return result;
  }
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, origin.x());
  bounds.setHigh(0, origin.x() + traversable.cols * r);
  bounds.setLow(1, origin.y());
  bounds.setHigh(1, origin.y() + traversable.rows * r);
  space->setBounds(bounds);
  const auto sampler_seed = static_cast<std::uint_fast32_t>(seed * 2654435761ULL + 1);
  auto cells = std::make_shared<std::vector<cv::Point>>();
  cv::findNonZero(traversable, *cells);
  space->setStateSamplerAllocator([sampler_seed, cells, origin, r](const ob::StateSpace* s) {
    return std::make_shared<TraversableSampler>(s, sampler_seed, cells, origin, r);
  });
  og::SimpleSetup setup(space);
  setup.setStateValidityChecker([&](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    return valid_at(v->values[0], v->values[1]);
  });
  // Check motions every half cell.
  setup.getSpaceInformation()->setStateValidityCheckingResolution(0.5 * r / space->getMaximumExtent());
  ob::ScopedState<> s(space), g(space);
  s[0] = start.x();
  s[1] = start.y();
  g[0] = goal.x();
  g[1] = goal.y();
  setup.setStartAndGoalStates(s, g, 0.5 * r);
  setup.setPlanner(std::make_shared<SeededRRTConnect>(setup.getSpaceInformation(),
                                                      static_cast<std::uint_fast32_t>(seed + 17)));
  // RRT-Connect checks the condition once per iteration: count them.
  unsigned iterations = 0;
  const ob::PlannerTerminationCondition cap([&iterations, &config] { return ++iterations > config.max_iterations; });
  const ob::PlannerStatus status = setup.solve(cap);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    result.reason = std::string("no path found (") + status.asString() + ")";
    return result;
  }
  og::PathGeometric& path = setup.getSolutionPath();
  if (config.simplify) {
    SeededSimplifier simplifier(setup.getSpaceInformation(), static_cast<std::uint_fast32_t>(seed + 29));
    simplifier.reduceVertices(path, 0, 0, 0.33);
    simplifier.collapseCloseVertices(path);
  }
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const auto* v = path.getState(i)->as<ob::RealVectorStateSpace::StateType>();
    result.path.emplace_back(v->values[0], v->values[1]);
  }
  for (size_t i = 1; i < result.path.size(); ++i) result.length += (result.path[i] - result.path[i - 1]).norm();
  result.ok = true;
  return result;
}

std::string OmplVersion() {
  return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
         std::to_string(OMPL_PATCH_VERSION);
}

}  // namespace zsn::agent
