#include "agent/eam/eam.h"
#include "agent/eam/visual_room.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace zsn::agent::eam {
namespace {

using api::ObjectCategory;
using api::RoomType;

// Answers a fixed room for each object it knows, uniform otherwise; counts calls.
class FakeClassifier final : public sbert::SceneClassifier {
 public:
  std::vector<double> Classify(const std::vector<std::string>& objects) const override {
    ++calls;
    std::vector<double> p(kRooms, 0.01);
    for (const std::string& o : objects) {
      if (o == "bed") p[static_cast<int>(RoomType::kBedroom)] += 1.0;
      if (o == "toilet") p[static_cast<int>(RoomType::kBathroom)] += 1.0;
    }
    double s = 0.0;
    for (double x : p) s += x;
    for (double& x : p) x /= s;
    return p;
  }
  std::string name() const override { return "fake"; }
  mutable int calls = 0;
};

// Predicts one room everywhere it is asked, with a floor probability of 0.9,
// and remembers the grid it was given.
// With `seen_room` >= 0 its own answer on every cell, observed ones included
// (RoomPrediction::model), is that room with a floor probability of 0.6.
class FakeInpainter final : public diffusion::Inpainter {
 public:
  explicit FakeInpainter(RoomType room, int seen_room = -1) : room_(room), seen_room_(seen_room) {}
  std::string name() const override { return "fake"; }
  diffusion::RoomPrediction Inpaint(const diffusion::PlanGrid& observed) const override {
    last = observed;
    std::array<double, kRooms> fill{};
    fill[static_cast<int>(room_)] = 1.0;
    diffusion::RoomPrediction p = diffusion::StartPrediction(observed, fill);
    p.floor.assign(observed.cells.size(), 0.9f);
    for (size_t i = 0; i < observed.cells.size(); ++i) {
      if (observed.cells[i] == diffusion::kUnknown) p.confidence[i] = 0.7f;
    }
    if (seen_room_ >= 0) {
      p.model.assign(observed.cells.size() * kRooms, 0.0f);
      for (size_t i = 0; i < observed.cells.size(); ++i) p.model[i * kRooms + seen_room_] = 1.0f;
      p.model_floor.assign(observed.cells.size(), 0.6f);
    }
    return p;
  }
  mutable diffusion::PlanGrid last;

 private:
  RoomType room_;
  int seen_room_;
};

// The robot at the origin facing +x; every pixel reads `z` (a wall `z` m ahead).
api::Observation Frame(double z) {
  const api::SensorSpec s;
  api::Observation o;
  o.depth.width = s.width;
  o.depth.height = s.height;
  o.depth.data.assign(static_cast<size_t>(s.width) * s.height, static_cast<float>(z));
  o.pose = api::Pose{0.0, 0.0, 0.0};
  return o;
}

// A detection of the box of pixels rows 50-69, columns 70-89 (the frame's centre).
Detection Box(ObjectCategory category, const api::Observation& o, float score = 1.0f) {
  const api::SensorSpec s;
  Detection d;
  d.category = category;
  d.score = score;
  for (int r = 50; r < 70; ++r) {
    for (int c = 70; c < 90; ++c) d.pixels.push_back(r * s.width + c);
  }
  d.min_row = 50, d.max_row = 69, d.min_col = 70, d.max_col = 89;
  d.position = api::BackProject(o.pose, s, 60, 80, o.depth.at(60, 80));
  d.distance = o.depth.at(60, 80);
  return d;
}

RoomVector OneHot(RoomType t) {
  RoomVector v{};
  v[static_cast<int>(t)] = 1.0f;
  return v;
}

// A 12 m square map whose origin is at (-6, -6).
EnvironmentalAttributesMap Map(EamConfig config = {}, std::shared_ptr<const sbert::SceneClassifier> c = nullptr,
                               std::shared_ptr<const diffusion::Inpainter> inpainter = nullptr) {
  return EnvironmentalAttributesMap(Eigen::Vector2d(-6.0, -6.0), 12.0, config, c ? FromSceneClassifier(c) : nullptr,
                                    std::move(inpainter));
}

// An occupancy frame matching the map: two rooms x < 0 and x > 0 split by a
// wall at x = 0 (0.1 m cells), with a 1 m door at y in [-0.5, 0.5] if `door`.
MapFrame TwoRooms(bool door) {
  MapFrame f;
  f.resolution = 0.1;
  f.origin = Eigen::Vector2d(-6.0, -6.0);
  f.grid = cv::Mat(120, 120, CV_8U, cv::Scalar(static_cast<int>(Cell::kFree)));
  f.grid(cv::Rect(0, 0, 120, 120)).setTo(static_cast<int>(Cell::kFree));
  f.grid.col(0).setTo(static_cast<int>(Cell::kObstacle));
  f.grid.col(119).setTo(static_cast<int>(Cell::kObstacle));
  f.grid.row(0).setTo(static_cast<int>(Cell::kObstacle));
  f.grid.row(119).setTo(static_cast<int>(Cell::kObstacle));
  f.grid.col(60).setTo(static_cast<int>(Cell::kObstacle));
  if (door) f.grid(cv::Rect(60, 55, 1, 10)).setTo(static_cast<int>(Cell::kFree));
  return f;
}

TEST(EamObjectLayer, SightingsRaiseItAndEmptyViewsLowerIt) {
  EnvironmentalAttributesMap m = Map();
  const api::SensorSpec s;
  const api::Observation o = Frame(2.0);
  const cv::Point bed = m.ToCell(Box(ObjectCategory::kBed, o).position.head<2>());
  const double prior = m.ObjectProbability(bed, ObjectCategory::kBed);
  EXPECT_NEAR(prior, 0.02, 1e-9);
  m.Observe(o, s, {Box(ObjectCategory::kBed, o)});
  const double once = m.ObjectProbability(bed, ObjectCategory::kBed);
  m.Observe(o, s, {Box(ObjectCategory::kBed, o)});
  const double twice = m.ObjectProbability(bed, ObjectCategory::kBed);
  EXPECT_GT(once, prior);
  EXPECT_GT(twice, once);
  EXPECT_NEAR(m.ObjectProbability(bed, ObjectCategory::kToilet), prior, 1e-9);  // other categories untouched
  // A weaker detection raises it less.
  EnvironmentalAttributesMap weak = Map();
  weak.Observe(o, s, {Box(ObjectCategory::kBed, o, 0.4f)});
  EXPECT_LT(weak.ObjectProbability(bed, ObjectCategory::kBed), once);
  // Seen empty: it falls back, never below the prior.
  for (int k = 0; k < 3; ++k) m.Observe(o, s, {});
  const double after = m.ObjectProbability(bed, ObjectCategory::kBed);
  EXPECT_LT(after, twice);
  for (int k = 0; k < 30; ++k) m.Observe(o, s, {});
  EXPECT_NEAR(m.ObjectProbability(bed, ObjectCategory::kBed), prior, 1e-9);
  // Cells the frame does not see keep what they had.
  EXPECT_FALSE(m.seen(m.ToCell(Eigen::Vector2d(-2.0, 0.0))));
  EXPECT_TRUE(m.seen(m.ToCell(Eigen::Vector2d(1.0, 0.0))));
}

TEST(EamExploration, AReadingClampedAtMaxDepthSeesNoFloorBeyondTheNearestSurface) {
  // Through a window nothing is hit: the floor outside is not seen.
  const api::SensorSpec s;
  EnvironmentalAttributesMap window = Map();
  window.Observe(Frame(s.max_depth), s, {});
  EXPECT_FALSE(window.seen(window.ToCell(Eigen::Vector2d(3.0, 0.0))));
  EXPECT_FALSE(window.seen(window.ToCell(Eigen::Vector2d(1.0, 0.0))));
  EnvironmentalAttributesMap wall = Map();
  wall.Observe(Frame(4.0), s, {});
  EXPECT_TRUE(wall.seen(wall.ToCell(Eigen::Vector2d(3.0, 0.0))));
  EXPECT_TRUE(wall.seen(wall.ToCell(Eigen::Vector2d(1.0, 0.0))));
}

TEST(EamExploration, ASurfaceSeenAtWallHeightIsMarkedTall) {
  // A wall 3 m ahead shows the camera points between 2.05 and 2.45 m high; one
  // 1.5 m ahead does not (the view ends at 1.8 m there).
  const api::SensorSpec s;
  auto tall_cells = [](const EnvironmentalAttributesMap& m, double x0, double x1) {
    const RoomTypeMap e = m.Export();
    int n = 0, elsewhere = 0;
    for (int r = 0; r < e.rows; ++r) {
      for (int c = 0; c < e.cols; ++c) {
        if (!e.tall[static_cast<size_t>(r) * e.cols + c]) continue;
        const double x = e.Center(r, c).x();
        (x >= x0 && x <= x1 ? n : elsewhere) += 1;
      }
    }
    return std::make_pair(n, elsewhere);
  };
  EnvironmentalAttributesMap far = Map();
  far.Observe(Frame(3.0), s, {});
  const auto [at_wall, off_wall] = tall_cells(far, 2.8, 3.2);
  EXPECT_GT(at_wall, 5);
  EXPECT_EQ(off_wall, 0);
  EnvironmentalAttributesMap near = Map();
  near.Observe(Frame(1.5), s, {});
  EXPECT_EQ(tall_cells(near, -6.0, 6.0).first, 0);
}

TEST(EamRoomLayer, ARegionTakesTheTypeOfAllItsObjectsOnCellsNoFrameWrote) {
  // The robot in the doorway of the two-room map looks east at a bed 4 m away;
  // frames write only within 1.5 m. With regions the east room's seen cells
  // beyond that take the bed's room from the region's object list.
  auto run = [](bool regions) {
    auto c = std::make_shared<FakeClassifier>();
    EamConfig config;
    config.object_radius = 0.0;
    config.write_range = 1.5;
    config.regions = regions;
    EnvironmentalAttributesMap m = Map(config, c);
    const api::SensorSpec s;
    const api::Observation o = Frame(4.0);
    for (int k = 0; k < 5; ++k) m.Update(o, s, {Box(ObjectCategory::kBed, o)}, [] { return TwoRooms(/*door=*/true); });
    return m.RoomType(m.ToCell(Eigen::Vector2d(3.0, 0.0)));
  };
  EXPECT_EQ(run(true), static_cast<int>(RoomType::kBedroom));
  EXPECT_EQ(run(false), -1);
}

// A west room (x < 0) and an east corridor (thin walls at y = -1.3 and 1.2) joined by a
// 0.8 m door at x = 0, with a table 0.6 m deep across the corridor at
// x in [1.6, 2.2], y in [-0.7, 0.7]: it leaves passages 0.5 m wide beside it.
MapFrame RoomAndFurnishedCorridor() {
  MapFrame f = TwoRooms(/*door=*/false);
  f.grid(cv::Rect(60, 47, 60, 1)).setTo(static_cast<int>(Cell::kObstacle));  // the corridor's walls
  f.grid(cv::Rect(60, 72, 60, 1)).setTo(static_cast<int>(Cell::kObstacle));
  f.grid(cv::Rect(60, 56, 1, 8)).setTo(static_cast<int>(Cell::kFree));       // the door, y in [-0.4, 0.4]
  f.grid(cv::Rect(76, 53, 6, 14)).setTo(static_cast<int>(Cell::kObstacle));  // the table
  return f;
}

TEST(EamRoomLayer, FurnitureDoesNotSplitARoomIntoRegionsAWallWithADoorDoes) {
  // From the west room the robot looks east through the door at a bed beyond
  // the table; frames write only 0.1 m around it. The corridor is one region
  // with the bed's objects on both sides of the table (the rule of all
  // obstacles split it there); the west room is another, without them.
  auto c = std::make_shared<FakeClassifier>();
  EamConfig config;
  config.object_radius = 0.0;
  config.write_range = 0.1;
  config.regions = true;
  EnvironmentalAttributesMap m = Map(config, c);
  const api::SensorSpec s;
  api::Observation o = Frame(4.9);
  o.pose.x = -1.5;
  const Detection bed = Box(ObjectCategory::kBed, o);
  ASSERT_GT(bed.position.x(), 2.6);  // beyond the table
  for (int k = 0; k < 5; ++k) m.Update(o, s, {bed}, [] { return RoomAndFurnishedCorridor(); });
  const int bedroom = static_cast<int>(RoomType::kBedroom);
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(3.0, 0.0))), bedroom);   // by the bed
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(0.9, 0.0))), bedroom);   // this side of the table
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(1.9, 0.95))), bedroom);  // the passage beside it
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(1.9, 0.0))), bedroom);   // the table itself
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(-0.4, 0.0))), -1);       // the west room, behind the door
}

TEST(EamRoomLayer, ACellJoinsTheRegionItIsReachedFromNotTheNearestAcrossAWall) {
  // A closet 0.8 m wide (no core of its own) runs east from the west room's
  // wall at x = 0 to a door at x = 3 into the east room. Its west end lies
  // 0.8 m from the west room's core, across the wall, and over 3 m from the
  // east room's; it is reached only through the door, so it is the east
  // room's.
  MapFrame f;
  f.resolution = 0.1;
  f.origin = Eigen::Vector2d(-6.0, -6.0);
  f.grid = cv::Mat(120, 120, CV_8U, cv::Scalar(static_cast<int>(Cell::kFree)));
  const int wall = static_cast<int>(Cell::kObstacle);
  f.grid.col(0).setTo(wall);
  f.grid.col(119).setTo(wall);
  f.grid.row(0).setTo(wall);
  f.grid.row(119).setTo(wall);
  f.grid.col(60).setTo(wall);                           // x = 0, no door
  f.grid.col(90).setTo(wall);                           // x = 3
  f.grid(cv::Rect(90, 56, 1, 8)).setTo(static_cast<int>(Cell::kFree));  // its door, y in [-0.4, 0.4]
  f.grid(cv::Rect(60, 55, 30, 1)).setTo(wall);          // the closet's walls
  f.grid(cv::Rect(60, 64, 30, 1)).setTo(wall);
  EamConfig config;
  config.regions = true;
  EnvironmentalAttributesMap m = Map(config);
  const Eigen::Vector2d west(-2.0, 0.0), closet(0.3, 0.0), east(5.0, 0.0), on_wall(0.1, 0.0);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(-5.9, -5.9), Eigen::Vector2d(5.9, 5.9), west, closet, east, on_wall}) {
    m.AddEvidence(m.ToCell(p), RoomVector{}, 0.0);  // seen, nothing said
  }
  m.SetOccupancy(f);
  const int w = m.region(m.ToCell(west)), c = m.region(m.ToCell(closet)), e = m.region(m.ToCell(east));
  EXPECT_GT(w, 0);
  EXPECT_GT(e, 0);
  EXPECT_NE(w, e);
  EXPECT_EQ(c, e);
  EXPECT_EQ(m.region(m.ToCell(on_wall)), 0);  // the wall at x = 0, seen: in no region
}

TEST(EamRoomLayer, TheFramesDescriptionIsClassifiedOnceAndWrittenOnTheNearView) {
  auto c = std::make_shared<FakeClassifier>();
  EamConfig config;
  config.object_radius = 0.0;  // the whole near view alike
  config.write_range = 1.5;
  EnvironmentalAttributesMap m = Map(config, c);
  const api::SensorSpec s;
  const api::Observation o = Frame(3.0);
  m.Observe(o, s, {});  // nothing detected: nothing written, nothing classified
  EXPECT_EQ(c->calls, 0);
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(1.0, 0.0))), -1);
  m.Observe(o, s, {Box(ObjectCategory::kBed, o), Box(ObjectCategory::kBed, o)});
  EXPECT_EQ(m.last_description(), "bed");  // sorted, each category once
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(1.0, 0.0))), static_cast<int>(RoomType::kBedroom));
  // Beyond write_range: seen, not labelled.
  EXPECT_TRUE(m.seen(m.ToCell(Eigen::Vector2d(2.5, 0.0))));
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(2.5, 0.0))), -1);
  // The same description again is answered from the cache.
  m.Observe(o, s, {Box(ObjectCategory::kBed, o)});
  EXPECT_EQ(c->calls, 1);
  // Below min_score: left out of C_t.
  m.Observe(o, s, {Box(ObjectCategory::kToilet, o, 0.1f)});
  EXPECT_EQ(c->calls, 1);
  // Evidence adds up: two toilet frames do not outweigh three bed frames.
  m.Observe(o, s, {Box(ObjectCategory::kToilet, o)});
  m.Observe(o, s, {Box(ObjectCategory::kToilet, o)});
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(1.0, 0.0))), static_cast<int>(RoomType::kBedroom));
  for (int k = 0; k < 3; ++k) m.Observe(o, s, {Box(ObjectCategory::kToilet, o)});
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(1.0, 0.0))), static_cast<int>(RoomType::kBathroom));
}

TEST(EamRoomLayer, ObjectCentricWritingFavoursCellsNearTheObjects) {
  auto c = std::make_shared<FakeClassifier>();
  EamConfig config;
  config.object_radius = 0.3;
  config.write_range = 3.0;
  EnvironmentalAttributesMap m = Map(config, c);
  const api::Observation o = Frame(2.5);
  m.Observe(o, api::SensorSpec{}, {Box(ObjectCategory::kBed, o)});
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(2.3, 0.0))), static_cast<int>(RoomType::kBedroom));  // by the bed
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(0.6, 0.0))), -1);  // 1.8 m from it
}

TEST(EamRoomLayer, AFrameClassifierWritesItsAnswerOnTheNearViewWithoutDetections) {
  VisualRoomConfig vc;
  vc.channels = 2;
  const auto visual = VisualRoomClassifier::Create(vc, 3);
  EamConfig config;
  config.write_range = 1.5;
  EnvironmentalAttributesMap m(Eigen::Vector2d(-6.0, -6.0), 12.0, config, AsRoomClassifier(visual), nullptr);
  api::Observation o = Frame(3.0);
  o.rgb.width = o.depth.width;
  o.rgb.height = o.depth.height;
  o.rgb.channels = 3;
  o.rgb.data.assign(static_cast<size_t>(o.rgb.width) * o.rgb.height * 3, 90);
  m.Observe(o, api::SensorSpec{}, {});
  const std::vector<double> p = visual->Classify(o.rgb);
  const int top = static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(1.0, 0.0))), top);
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(2.5, 0.0))), -1);  // beyond write_range
  EXPECT_EQ(m.stats().classifications, 1);
}

TEST(EamPropagation, FillsTheRoomAndStopsAtWalls) {
  EnvironmentalAttributesMap m = Map();
  m.AddEvidence(m.ToCell(Eigen::Vector2d(-3.0, 0.0)), OneHot(RoomType::kKitchen));
  for (double x : {-5.5, 5.5}) m.AddEvidence(m.ToCell(Eigen::Vector2d(x, 5.5)), RoomVector{});  // the known part spans both rooms
  m.AddEvidence(m.ToCell(Eigen::Vector2d(5.5, -5.5)), RoomVector{});
  m.SetOccupancy(TwoRooms(/*door=*/false));
  m.Propagate(80);
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(-1.0, 3.0))), static_cast<int>(RoomType::kKitchen));
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(-5.0, -5.0))), static_cast<int>(RoomType::kKitchen));
  // The wall has no gap: nothing crosses.
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(1.0, 0.0))), -1);
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(4.0, 3.0))), -1);
  EXPECT_EQ(m.state(m.ToCell(Eigen::Vector2d(0.05, 3.0))), 2);
}

// Both rooms seen in a 1 m patch each, the kitchen's 3 m from the door, the
// bedroom's 4 m from it; propagated to convergence.
EnvironmentalAttributesMap SeededRooms(const EamConfig& config) {
  EnvironmentalAttributesMap m = Map(config);
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) {
      m.AddEvidence(m.ToCell(Eigen::Vector2d(-3.0, 0.0)) + cv::Point(dx, dy), OneHot(RoomType::kKitchen));
      m.AddEvidence(m.ToCell(Eigen::Vector2d(3.5, 2.0)) + cv::Point(dx, dy), OneHot(RoomType::kBedroom));
    }
  }
  for (double x : {-5.5, 5.5}) m.AddEvidence(m.ToCell(Eigen::Vector2d(x, -5.5)), RoomVector{});
  m.AddEvidence(m.ToCell(Eigen::Vector2d(-5.5, 5.5)), RoomVector{});
  m.SetOccupancy(TwoRooms(/*door=*/true));
  m.Propagate(1000);
  return m;
}

TEST(EamPropagation, ADoorLetsLittleThroughAndTheBoundaryStaysAtIt) {
  const EnvironmentalAttributesMap m = SeededRooms({});
  const int bedroom = static_cast<int>(RoomType::kBedroom), kitchen = static_cast<int>(RoomType::kKitchen);
  EXPECT_EQ(m.state(m.ToCell(Eigen::Vector2d(0.05, 0.0))), 1);  // the door is open
  // Each room keeps its own type up to the door, however near the other's evidence is.
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0.5, 0.0), Eigen::Vector2d(2.0, 0.0), Eigen::Vector2d(3.0, -4.0)}) {
    EXPECT_EQ(m.RoomType(m.ToCell(p)), bedroom) << p.transpose();
  }
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(-0.5, 0.0))), kitchen);
  EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(-5.0, 5.0))), kitchen);
  // Without the door's damping the kitchen reaches farther into the bedroom.
  EamConfig open;
  open.door_weight = 1.0;
  const EnvironmentalAttributesMap n = SeededRooms(open);
  const cv::Point probe = m.ToCell(Eigen::Vector2d(1.0, 0.0));
  EXPECT_LT(m.Rooms(probe)[kitchen], 0.9f * n.Rooms(probe)[kitchen]);
}

// Observe every frame and Refresh when the caller reads its map (the
// navigation loop, at its plans) gives the propagation on that schedule:
// once propagate_every frames were observed since the last, at the next
// Refresh, reading the occupancy once; Update (Observe + Refresh each frame)
// propagates every propagate_every frames.
TEST(EamPropagation, RefreshPropagatesOnceEnoughFramesWereObserved) {
  EamConfig config;
  config.propagate_every = 5;
  auto classifier = std::make_shared<FakeClassifier>();
  EnvironmentalAttributesMap m = Map(config, classifier);
  const api::Observation o = Frame(3.0);
  const std::vector<Detection> bed{Box(ObjectCategory::kBed, o)};
  int reads = 0;
  auto occupancy = [&reads] {
    ++reads;
    return TwoRooms(/*door=*/true);
  };
  for (int i = 0; i < 4; ++i) m.Observe(o, api::SensorSpec{}, bed);
  m.Refresh(Eigen::Vector2d::Zero(), occupancy);
  EXPECT_EQ(m.stats().propagations, 0);  // four frames: not due
  EXPECT_EQ(reads, 0);
  for (int i = 0; i < 3; ++i) m.Observe(o, api::SensorSpec{}, bed);
  m.Refresh(Eigen::Vector2d::Zero(), occupancy);
  EXPECT_EQ(m.stats().propagations, 1);  // seven frames since the start
  EXPECT_EQ(reads, 1);
  m.Refresh(Eigen::Vector2d::Zero(), occupancy);
  EXPECT_EQ(m.stats().propagations, 1);  // none observed since
  EXPECT_EQ(reads, 1);
  EXPECT_EQ(m.state(m.ToCell(Eigen::Vector2d(0.05, 1.0))), 2);  // the read frame's wall

  EnvironmentalAttributesMap u = Map(config, classifier);
  int update_reads = 0;
  for (int i = 0; i < 12; ++i) {
    u.Update(o, api::SensorSpec{}, bed, [&update_reads] {
      ++update_reads;
      return TwoRooms(/*door=*/true);
    });
  }
  EXPECT_EQ(u.stats().propagations, 2);  // frames 5 and 10
  EXPECT_EQ(update_reads, 2);
}

TEST(EamPrediction, UnseenCellsTakeTheModelsRoomSeenOnesKeepTheirs) {
  auto inpainter = std::make_shared<FakeInpainter>(RoomType::kHallway);
  EnvironmentalAttributesMap m = Map({}, nullptr, inpainter);
  const cv::Point seen = m.ToCell(Eigen::Vector2d(-3.0, 0.0));
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) m.AddEvidence(seen + cv::Point(dx, dy), OneHot(RoomType::kKitchen));
  }
  m.SetOccupancy(TwoRooms(/*door=*/false));
  m.Predict(Eigen::Vector2d(-3.0, 0.0));
  EXPECT_EQ(m.stats().predictions, 1);
  EXPECT_EQ(m.RoomType(seen), static_cast<int>(RoomType::kKitchen));
  const cv::Point unseen = m.ToCell(Eigen::Vector2d(-2.0, 2.0));
  EXPECT_TRUE(m.predicted(unseen));
  EXPECT_EQ(m.RoomType(unseen), static_cast<int>(RoomType::kHallway));
  // The model's grid: the kitchen block where it was seen (1 m: about 4 x 4 of its cells).
  const diffusion::PlanGrid& g = inpainter->last;
  ASSERT_EQ(g.size, diffusion::kGridSize);
  int kitchens = 0;
  for (uint8_t v : g.cells) kitchens += v == static_cast<uint8_t>(RoomType::kKitchen);
  EXPECT_GE(kitchens, 9);
  EXPECT_LE(kitchens, 25);
  const RoomTypeMap e = m.Export();
  const size_t ui = static_cast<size_t>(unseen.y) * e.cols + unseen.x;
  EXPECT_EQ(e.predicted[ui], 1);
  EXPECT_EQ(e.observed[ui], 0);
  EXPECT_NEAR(e.confidence[ui], 0.7f, 1e-6);
  const size_t si = static_cast<size_t>(seen.y) * e.cols + seen.x;
  EXPECT_EQ(e.observed[si], 1);
  EXPECT_EQ(e.predicted[si], 0);
  EXPECT_EQ(e.type[si], static_cast<int8_t>(RoomType::kKitchen));
  // The same kitchen cell seen and one call, under other rules.
  auto predicted_under = [&](const EamConfig& config) {
    EnvironmentalAttributesMap r = Map(config, nullptr, inpainter);
    r.AddEvidence(seen, OneHot(RoomType::kKitchen));
    r.Predict(Eigen::Vector2d(-3.0, 0.0));
    return r;
  };
  // A floor probability below min_floor: not a prediction.
  EamConfig strict;
  strict.min_floor = 0.95;
  EXPECT_FALSE(predicted_under(strict).predicted(unseen));
  // A type less sure than min_prediction (the model's 0.7 against 0.75): not a prediction, no
  // type; the cell's belief (what MHR weighs behind a frontier) is still the model's.
  EamConfig unsure;
  unsure.min_prediction = 0.75;
  const EnvironmentalAttributesMap u = predicted_under(unsure);
  EXPECT_FALSE(u.predicted(unseen));
  EXPECT_EQ(u.RoomType(unseen), -1);
  RoomVector belief{};
  double floor = 0.0;
  ASSERT_TRUE(u.UnseenBelief(unseen, &belief, &floor));
  EXPECT_EQ(std::max_element(belief.begin(), belief.end()) - belief.begin(), static_cast<int>(RoomType::kHallway));
  unsure.min_prediction = 0.65;
  EXPECT_TRUE(predicted_under(unsure).predicted(unseen));
}

// A kitchen seen on the 5 x 5 cells around `at` (1 m square).
void SeeKitchen(EnvironmentalAttributesMap& m, const Eigen::Vector2d& at) {
  const cv::Point seen = m.ToCell(at);
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) m.AddEvidence(seen + cv::Point(dx, dy), OneHot(RoomType::kKitchen));
  }
}

// eam_seen_prediction: the model's answer on the seen cells (its estimate of
// their true type) joins their own with weight w, types a seen cell without
// one where it gives a room at least min_floor, and never reaches the
// model's input, which shows the observed types as in training.
TEST(EamPrediction, SeenCellsTakeTheModelsAnswerWithItsWeightButTheModelIsShownTheirOwn) {
  auto inpainter = std::make_shared<FakeInpainter>(RoomType::kHallway, static_cast<int>(RoomType::kBathroom));
  auto build = [&](double w, double min_floor) {
    EamConfig c;
    c.seen_prediction = w;
    c.min_floor = min_floor;
    EnvironmentalAttributesMap m = Map(c, nullptr, inpainter);
    SeeKitchen(m, Eigen::Vector2d(-3.0, 0.0));
    m.AddEvidence(m.ToCell(Eigen::Vector2d(-2.0, -2.0)), RoomVector{});  // seen, no room evidence
    m.SetOccupancy(TwoRooms(/*door=*/false));
    return m;
  };
  const int kitchen = static_cast<int>(RoomType::kKitchen), bathroom = static_cast<int>(RoomType::kBathroom);
  {
    EnvironmentalAttributesMap m = build(1.0, 0.25);
    const cv::Point seen = m.ToCell(Eigen::Vector2d(-3.0, 0.0)), bare = m.ToCell(Eigen::Vector2d(-2.0, -2.0));
    EXPECT_EQ(m.RoomType(seen), kitchen);  // no call yet
    EXPECT_EQ(m.RoomType(bare), -1);
    m.Predict(Eigen::Vector2d(-3.0, 0.0));
    EXPECT_EQ(m.RoomType(seen), bathroom);
    EXPECT_EQ(m.RoomType(bare), bathroom);
    EXPECT_TRUE(m.seen(bare));
    EXPECT_FALSE(m.predicted(bare));
    const RoomTypeMap e = m.Export();
    ASSERT_EQ(e.observed_type.size(), e.size());
    const size_t si = static_cast<size_t>(seen.y) * e.cols + seen.x, bi = static_cast<size_t>(bare.y) * e.cols + bare.x;
    EXPECT_EQ(e.type[si], bathroom);
    EXPECT_EQ(e.observed_type[si], kitchen);
    EXPECT_EQ(e.type[bi], bathroom);
    EXPECT_EQ(e.observed_type[bi], -1);
    EXPECT_EQ(e.predicted[si], 0);
    // The next call is shown the kitchen, not the model's bathroom.
    m.Predict(Eigen::Vector2d(-3.0, 0.0));
    int kitchens = 0, bathrooms = 0;
    for (uint8_t v : inpainter->last.cells) kitchens += v == kitchen, bathrooms += v == bathroom;
    EXPECT_GE(kitchens, 9);
    EXPECT_EQ(bathrooms, 0);
    // Unseen cells still take the inpainting.
    EXPECT_EQ(m.RoomType(m.ToCell(Eigen::Vector2d(-2.0, 2.0))), static_cast<int>(RoomType::kHallway));
  }
  {
    // A weight below one half leaves the observed type first, mixed.
    EnvironmentalAttributesMap m = build(0.4, 0.25);
    const cv::Point seen = m.ToCell(Eigen::Vector2d(-3.0, 0.0));
    m.Predict(Eigen::Vector2d(-3.0, 0.0));
    const RoomVector v = m.Rooms(seen);
    EXPECT_NEAR(v[kitchen], 0.6f, 1e-5);
    EXPECT_NEAR(v[bathroom], 0.4f, 1e-5);
  }
  {
    // The model's floor probability (0.6) below min_floor: an untyped seen cell stays untyped.
    EnvironmentalAttributesMap m = build(1.0, 0.7);
    const cv::Point seen = m.ToCell(Eigen::Vector2d(-3.0, 0.0)), bare = m.ToCell(Eigen::Vector2d(-2.0, -2.0));
    m.Predict(Eigen::Vector2d(-3.0, 0.0));
    EXPECT_EQ(m.RoomType(bare), -1);
    EXPECT_EQ(m.RoomType(seen), bathroom);
  }
  {
    // Off: the observed types, and no second layer.
    EnvironmentalAttributesMap m = build(0.0, 0.25);
    const cv::Point seen = m.ToCell(Eigen::Vector2d(-3.0, 0.0));
    m.Predict(Eigen::Vector2d(-3.0, 0.0));
    EXPECT_EQ(m.RoomType(seen), kitchen);
    EXPECT_TRUE(m.Export().observed_type.empty());
  }
}

// eam_window_on_robot centres the inpainter's 16 m window on the robot, not
// on the seen part; eam_keep_beliefs keeps the last belief of the cells a
// later call's window leaves out.
TEST(EamPrediction, TheWindowCanFollowTheRobotAndCellsItLeavesKeepTheirBelief) {
  auto inpainter = std::make_shared<FakeInpainter>(RoomType::kHallway, static_cast<int>(RoomType::kBathroom));
  auto build = [&](bool on_robot, bool keep) {
    EamConfig c;
    c.window_on_robot = on_robot;
    c.keep_beliefs = keep;
    // A 40 m map, the origin at (-20, -20); a kitchen seen around (-3, 0).
    EnvironmentalAttributesMap m(Eigen::Vector2d(-20.0, -20.0), 40.0, c, nullptr, inpainter);
    SeeKitchen(m, Eigen::Vector2d(-3.0, 0.0));
    return m;
  };
  {
    // On the seen part: (-3, 0) is the window's centre, (-10, 0) inside it.
    EnvironmentalAttributesMap m = build(false, false);
    m.Predict(Eigen::Vector2d(6.0, 0.0));
    EXPECT_TRUE(m.predicted(m.ToCell(Eigen::Vector2d(-10.0, 0.0))));
    EXPECT_FALSE(m.predicted(m.ToCell(Eigen::Vector2d(12.0, 0.0))));
  }
  for (bool keep : {false, true}) {
    // On the robot: first at (-3, 0), then at (14, 0), whose window holds (12, 0) but not (-10, 0).
    EnvironmentalAttributesMap m = build(true, keep);
    const cv::Point far_west = m.ToCell(Eigen::Vector2d(-10.0, 0.0)), east = m.ToCell(Eigen::Vector2d(12.0, 0.0));
    const cv::Point kitchen = m.ToCell(Eigen::Vector2d(-3.0, 0.0));
    m.Predict(Eigen::Vector2d(-3.0, 0.0));  // first on the kitchen: far_west predicted, the kitchen answered
    EXPECT_TRUE(m.predicted(far_west));
    EXPECT_EQ(m.RoomType(kitchen), static_cast<int>(RoomType::kBathroom));
    m.Predict(Eigen::Vector2d(14.0, 0.0));  // then 17 m east: neither in the window
    EXPECT_TRUE(m.predicted(east));
    EXPECT_EQ(m.predicted(far_west), keep) << keep;
    EXPECT_EQ(m.RoomType(kitchen), static_cast<int>(keep ? RoomType::kBathroom : RoomType::kKitchen)) << keep;
  }
}

TEST(EamPrediction, ThinObstaclesAreWallsForTheModelThickOnesAreNot) {
  auto inpainter = std::make_shared<FakeInpainter>(RoomType::kHallway);
  EnvironmentalAttributesMap m = Map({}, nullptr, inpainter);
  m.AddEvidence(m.ToCell(Eigen::Vector2d(-5.9, -5.9)), RoomVector{});
  m.AddEvidence(m.ToCell(Eigen::Vector2d(5.9, 5.9)), RoomVector{});
  MapFrame f = TwoRooms(false);
  f.grid(cv::Rect(20, 20, 15, 15)).setTo(static_cast<int>(Cell::kObstacle));  // a 1.5 m block of furniture
  m.SetOccupancy(f);
  m.Predict(Eigen::Vector2d(0.0, 0.0));
  const diffusion::PlanGrid& g = inpainter->last;
  // The window is centred on the known part (the map's centre): the wall at x = 0 is column 32 or 31.
  int wall_rows = 0;
  for (int r = 10; r < 54; ++r) wall_rows += g.at(r, 31) == diffusion::kWall || g.at(r, 32) == diffusion::kWall;
  EXPECT_EQ(wall_rows, 44);
  // No cell of the block (x, y from -4 to -2.5 m), its corners and faces included, is a wall.
  const PlanWindow w{Eigen::Vector2d::Zero(), diffusion::kGridSize, diffusion::kCellSize};
  for (int r = 0; r < g.size; ++r) {
    for (int c = 0; c < g.size; ++c) {
      const Eigen::Vector2d p = w.Center(r, c);
      if (p.x() < -4.1 || p.x() > -2.4 || p.y() < -4.1 || p.y() > -2.4) continue;
      EXPECT_NE(g.at(r, c), diffusion::kWall) << "the block at (" << p.x() << ", " << p.y() << ")";
    }
  }
}

TEST(EamFrontiers, AFrontierCarriesTheRoomsAroundIt) {
  EnvironmentalAttributesMap m = Map();
  for (double y = -1.0; y <= 1.0; y += 0.2) m.AddEvidence(m.ToCell(Eigen::Vector2d(2.0, y)), OneHot(RoomType::kOffice));
  MapFrame f = TwoRooms(false);
  Frontier fr;
  for (int y = 55; y < 65; ++y) fr.cells.push_back(cv::Point(80, y));  // x = 2.05 m
  fr.centroid = Eigen::Vector2d(2.05, 0.0);
  const RoomVector v = m.FrontierRooms(fr, f, 0.5);
  EXPECT_NEAR(v[static_cast<int>(RoomType::kOffice)], 1.0f, 1e-5);
  Frontier far;
  far.cells = {cv::Point(10, 10)};
  far.centroid = Eigen::Vector2d(-5.0, -5.0);
  const RoomVector none = m.FrontierRooms(far, f, 0.5);
  EXPECT_EQ(none[static_cast<int>(RoomType::kOffice)], 0.0f);
}

TEST(EamExport, ObjectsAndFrontiersGoWithTheRoomMap) {
  EnvironmentalAttributesMap m = Map();
  const api::Observation o = Frame(2.0);
  const cv::Point bed = m.ToCell(Box(ObjectCategory::kBed, o).position.head<2>());
  m.Observe(o, api::SensorSpec{}, {Box(ObjectCategory::kBed, o)});
  RoomTypeMap e = m.Export();
  EXPECT_EQ(e.object[static_cast<size_t>(bed.y) * e.cols + bed.x], -1);  // one sighting: below 50%
  for (int k = 0; k < 6; ++k) m.Observe(o, api::SensorSpec{}, {Box(ObjectCategory::kBed, o)});  // 1 + 6 * (1 - 0.3) log-odds
  e = m.Export();
  EXPECT_EQ(e.object[static_cast<size_t>(bed.y) * e.cols + bed.x], static_cast<int8_t>(ObjectCategory::kBed));
  EXPECT_EQ(e.object[0], -1);
  for (double y = -1.0; y <= 1.0; y += 0.2) m.AddEvidence(m.ToCell(Eigen::Vector2d(-4.0, y)), OneHot(RoomType::kOffice));
  Frontier f;
  for (int y = 55; y < 65; ++y) f.cells.push_back(cv::Point(20, y));  // x = -3.95 m on TwoRooms' frame
  f.centroid = Eigen::Vector2d(-3.95, 0.0);
  m.SetFrontiers({f}, TwoRooms(false));
  e = m.Export();
  ASSERT_EQ(e.frontiers.size(), 1u);
  EXPECT_EQ(e.frontiers[0].room, static_cast<int>(RoomType::kOffice));
  EXPECT_NEAR(e.frontiers[0].centroid.x(), -3.95, 1e-12);
}

TEST(Eam, BadConfigsAreErrors) {
  EamConfig bad;
  bad.cell = 0.0;
  EXPECT_THROW(Map(bad), Error);
  EamConfig every;
  every.classify_every = 0;
  EXPECT_THROW(Map(every), Error);
  EamConfig heavy;
  heavy.seen_prediction = 1.5;
  EXPECT_THROW(Map(heavy), Error);
  EnvironmentalAttributesMap m = Map();
  EXPECT_THROW(m.AddEvidence(cv::Point(-1, 0), RoomVector{}), Error);
}


// The privileged room oracle: the truth replaces the room layer where the
// oracle gives it (observed cells, every cell, or the unseen ones only),
// whatever the evidence says; nothing else is predicted.
TEST(Eam, TheRoomOracleIsTheTruthOnTheCellsItCovers) {
  auto truth = [](const Eigen::Vector2d& p) {
    if (std::abs(p.y()) > 5.0) return -1;  // outside the house
    return static_cast<int>(p.x() < 0.0 ? RoomType::kBathroom : RoomType::kKitchen);
  };
  RoomVector living{};
  living[static_cast<int>(RoomType::kLivingRoom)] = 1.0f;
  for (const bool unseen_too : {false, true}) {
    EnvironmentalAttributesMap m = Map();
    m.SetRoomOracle(truth, unseen_too);
    EXPECT_TRUE(m.room_oracle());
    const cv::Point seen = m.ToCell({-3.0, 0.0}), unseen = m.ToCell({3.0, 0.0}), outside = m.ToCell({3.0, 5.9});
    m.AddEvidence(seen, living);  // the agent's own evidence says living room
    EXPECT_EQ(m.RoomType(seen), static_cast<int>(RoomType::kBathroom));
    EXPECT_FLOAT_EQ(m.Rooms(seen)[static_cast<int>(RoomType::kBathroom)], 1.0f);
    EXPECT_EQ(m.RoomType(unseen), unseen_too ? static_cast<int>(RoomType::kKitchen) : -1);
    EXPECT_EQ(m.predicted(unseen), unseen_too);
    EXPECT_EQ(m.RoomType(outside), -1);
    const agent::RoomTypeMap e = m.Export();
    const size_t i = static_cast<size_t>(unseen.y) * e.cols + unseen.x, j = static_cast<size_t>(seen.y) * e.cols + seen.x;
    EXPECT_EQ(e.type[i], unseen_too ? static_cast<int8_t>(RoomType::kKitchen) : -1);
    EXPECT_EQ(e.predicted[i], unseen_too ? 1 : 0);
    EXPECT_EQ(e.type[j], static_cast<int8_t>(RoomType::kBathroom));
    EXPECT_EQ(e.observed[j], 1);
    EXPECT_FLOAT_EQ(e.confidence[j], 1.0f);
  }
  // The truth on the unseen cells only (a perfect inpainter): the seen cell
  // keeps the agent's own living room.
  EnvironmentalAttributesMap inpainted = Map();
  inpainted.SetRoomOracle(truth, /*unseen_too=*/true, /*seen_too=*/false);
  const cv::Point seen = inpainted.ToCell({-3.0, 0.0}), unseen = inpainted.ToCell({3.0, 0.0});
  inpainted.AddEvidence(seen, living);
  EXPECT_EQ(inpainted.RoomType(seen), static_cast<int>(RoomType::kLivingRoom));
  EXPECT_EQ(inpainted.RoomType(unseen), static_cast<int>(RoomType::kKitchen));
  EXPECT_TRUE(inpainted.predicted(unseen));
  EXPECT_FALSE(inpainted.predicted(seen));
  RoomVector belief{};
  double floor = 0.0;
  EXPECT_FALSE(inpainted.UnseenBelief(seen, &belief, &floor));
  ASSERT_TRUE(inpainted.UnseenBelief(unseen, &belief, &floor));
  EXPECT_DOUBLE_EQ(floor, 1.0);
  EXPECT_FLOAT_EQ(belief[static_cast<int>(RoomType::kKitchen)], 1.0f);
  EXPECT_EQ(inpainted.RoomType(inpainted.ToCell({3.0, 5.9})), -1);  // outside the house
  const agent::RoomTypeMap e = inpainted.Export();
  const size_t si = static_cast<size_t>(seen.y) * e.cols + seen.x, ui = static_cast<size_t>(unseen.y) * e.cols + unseen.x;
  EXPECT_EQ(e.type[si], static_cast<int8_t>(RoomType::kLivingRoom));
  EXPECT_EQ(e.observed[si], 1);
  EXPECT_EQ(e.predicted[si], 0);
  EXPECT_EQ(e.type[ui], static_cast<int8_t>(RoomType::kKitchen));
  EXPECT_EQ(e.predicted[ui], 1);
  EXPECT_THROW(inpainted.SetRoomOracle(truth, false, false), Error);
  // Without the oracle the agent's evidence rules.
  EnvironmentalAttributesMap own = Map();
  EXPECT_FALSE(own.room_oracle());
  own.AddEvidence(own.ToCell({-3.0, 0.0}), living);
  EXPECT_EQ(own.RoomType(own.ToCell({-3.0, 0.0})), static_cast<int>(RoomType::kLivingRoom));
}

}  // namespace
}  // namespace zsn::agent::eam
