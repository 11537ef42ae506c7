// The Environmental Attributes Map (the paper's EAM, Algorithm 1): a 2D grid
// on the agent's map frame with three layers, built only from observations.
//
//  object layer       per cell and object category, log-odds above a prior:
//                     every frame, each cell the frame sees loses `miss` for
//                     every category, then each cell under a detection's mask
//                     (pixels back-projected with depth and pose) gains
//                     `hit * score` for the detected category (once per frame);
//                     clamped to [0, max_logodds]. So repeated sightings raise
//                     it and cells seen empty lower it. No randomness.
//  room-type layer    per frame, the detected categories (score >= min_score)
//                     form the scene description C_t; a room classifier turns
//                     it into a room-type vector p_t, written (summed, weighted
//                     by how sure it is: 1 - H(p_t) / log R) on the cells seen
//                     this frame within write_range that are not obstacles.
//                     Then, on the free cells of the occupancy map, the
//                     propagation e <- (d + alpha sum_n w_n e_n) / (|d| + alpha sum_n w_n)
//                     over free 8-neighbours n (d: the cell's own normalised
//                     evidence with |d| = 1, or 0 if none; every free
//                     neighbour counts in the denominator, with a vector or
//                     not, so the mass, a confidence, thins out away from
//                     evidence and across doors), `iterations` Jacobi sweeps every
//                     `propagate_every` frames; w_n = 1/8, times door_weight
//                     where either cell is narrow (obstacles on both sides,
//                     along x or along y, within door_clearance: doorways and
//                     passages let little through); obstacles and unknown
//                     cells stop it.
//  exploration layer  seen / unseen cells (view fans of the depth frames); the
//                     frontiers of agent/mapping get the room vector of the
//                     cells around them (observed or predicted).
//  prediction         on events (every diffusion_every frames, or when the
//                     room type under the robot changes, at least
//                     diffusion_min_gap frames apart and after the start) an Inpainter fills the
//                     unseen cells on its own grid (64 x 64 cells of 0.25 m,
//                     resampled nearest-cell to and from this map: plan_window.h);
//                     predicted ones take the model's distribution and
//                     confidence; seen ones its answer on them with weight
//                     seen_prediction (the inpainter is shown their observed
//                     types).
//
// The argmax of a cell's vector is its room type. Everything here depends on
// the observations only; the harness reads `Export()` to score SUC and EPP.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "agent/diffusion/inpainter.h"
#include "agent/eam/inpainter_input.h"
#include "agent/api/room_type_map.h"
#include "agent/eam/room_classifier.h"
#include "agent/mapping/frontiers.h"
#include "agent/mapping/occupancy_map.h"
#include "agent/perception/detector.h"
#include "agent/sbert/classifier.h"
#include "core/taxonomy.h"
#include "sim/api/types.h"

namespace zsn::agent::eam {

inline constexpr int kRooms = api::kNumRoomTypes;
inline constexpr int kObjects = api::kNumObjectCategories;
using RoomVector = std::array<float, kRooms>;

struct EamConfig {
  double cell = 0.2;             // m; a whole multiple of the occupancy map's cell
  int stride = 4;                // depth pixels sampled every stride rows and columns
  // Object layer.
  double hit = 1.0;              // log-odds a detection adds (times its score)
  double miss = 0.3;             // log-odds a frame that sees a cell takes from each category
  double max_logodds = 6.0;
  double object_prior = 0.02;    // the probability of a category in a cell before evidence
  int mask_samples = 200;        // mask pixels back-projected per detection at most
  // Room-type layer.
  double min_score = 0.3;        // detections below this are not in C_t
  double write_range = 3.5;      // m from the camera
  double local_radius = 0.0;     // m: > 0: one description per detected object, of the objects this near it
                                 // (each written around its object); 0: the frame's whole C_t (the paper)
  // Rooms from the map's structure: the space split into regions where the
  // walls narrow it (walls only, by the inpainter's wall rule: furniture
  // stands inside its room; the cores farther than region_clearance from
  // every wall are labelled, and every other cell takes the core it is
  // reached from first without crossing a wall: a doorway up to twice
  // region_clearance wide has no core and is cut); a frame's detections are
  // described region by region (the objects in one region form its C_t), and
  // each description is written only on its region's cells. A cell not yet
  // in a region takes the frame's whole C_t. false: the frame's C_t on every
  // near cell (the paper's rule).
  bool regions = false;
  double region_clearance = 0.5;  // m
  // Fusion over frames, by region: each region's objects (the object layer's
  // categories at least region_min_logodds above the prior on its cells,
  // furniture included; a wall cell counts for the core nearest it)
  // classified together; the
  // region's seen cells take that answer (weight region_weight against the
  // frames' own evidence, normalised, at 1). 0: off.
  double region_weight = 2.0;
  double region_min_logodds = 2.0;
  double object_radius = 1.0;    // m: a cell takes exp(-d^2 / 2 r^2) of the frame's vector, d to the nearest
                                 // detected object of C_t (cells under 5% skipped); 0: the whole near fan alike
  int classify_every = 1;        // frames between classifications (a slow classifier: more)
  double alpha = 0.5;
  int iterations = 3;
  int propagate_every = 5;       // frames
  double door_clearance = 0.6;   // m: a cell with obstacles this near on both sides is narrow
  double door_weight = 0.1;
  // Prediction.
  bool diffusion = true;
  int diffusion_every = 100;     // frames between calls; 0: on room changes only
  int diffusion_min_gap = 25;    // frames at least between two calls
  double min_floor = 0.25;       // a predicted cell must be a room with at least this probability
  double min_prediction = 0.3;   // and its type at least this share of its vector (docs/eam.md)
  WallRule wall;                 // which obstacles the inpainter is shown as walls
  // The model's answer on the seen cells (RoomPrediction::model: the
  // inpainter trained on the EAM's own maps against the true plan estimates
  // a seen cell's true type from its noisy one and the context): at each
  // call every seen cell of the window keeps it; a seen cell's vector is
  // then (1 - w) its own + w the model's, w = seen_prediction, and one
  // without its own takes the model's where that gives a room at least
  // min_floor. 0: off (seen cells keep their observed type). The inpainter's
  // input is always the observed types, as in training. 0.75 chosen on the
  // validation houses (docs/eam.md, "The model's answer on the seen cells").
  double seen_prediction = 0.75;
  // Where the inpainter's window lies (16 m square): false, centred on the
  // seen part while it fits (else on the robot), so a seen part 14 m across
  // leaves 1 m of prediction beyond its frontiers; true, always on the robot.
  bool window_on_robot = false;
  // Cells outside a call's window keep the belief of the last call that
  // covered them (predicted types, the answer on seen cells); false: they
  // lose it.
  bool keep_beliefs = false;
};

struct EamStats {
  int frames = 0;
  int classifications = 0;       // classifier calls (cache misses)
  int descriptions = 0;          // frames with a non-empty C_t
  int propagations = 0;
  int predictions = 0;           // inpainter calls
  double predict_seconds = 0.0;  // time spent in the inpainter
};

class EnvironmentalAttributesMap {
 public:
  // The grid covers the occupancy map's square (its origin and size). A null
  // classifier leaves the room layer empty; a null inpainter predicts nothing.
  EnvironmentalAttributesMap(const OccupancyMap& occupancy, const EamConfig& config,
                             std::shared_ptr<const RoomClassifier> classifier,
                             std::shared_ptr<const diffusion::Inpainter> inpainter);
  // The same on a given frame geometry (origin, cells of `resolution`, size).
  EnvironmentalAttributesMap(const Eigen::Vector2d& origin, double map_size, const EamConfig& config,
                             std::shared_ptr<const RoomClassifier> classifier,
                             std::shared_ptr<const diffusion::Inpainter> inpainter);

  // One frame: Observe, then Refresh.
  void Update(const api::Observation& observation, const api::SensorSpec& sensor,
              const std::vector<Detection>& detections, const std::function<MapFrame()>& occupancy);
  // What needs the occupancy map, when due: the propagation once
  // propagate_every frames have been observed since the last one, and a
  // prediction (on the schedule above, the robot at `robot`). `occupancy` is
  // called only then (reading the occupancy map projects it). A caller that
  // reads the map on its own schedule (the navigation loop, at its plans)
  // calls Observe every frame and Refresh after its own read, so the map is
  // projected once.
  void Refresh(const Eigen::Vector2d& robot, const std::function<MapFrame()>& occupancy);

  // The parts, for tests and callers with their own schedule.
  void Observe(const api::Observation& observation, const api::SensorSpec& sensor,
               const std::vector<Detection>& detections);
  void SetOccupancy(const MapFrame& occupancy);  // obstacle / free per cell (any obstacle below: obstacle)
  void Propagate(int iterations);
  void Predict(const Eigen::Vector2d& robot);  // one inpainter call around the known part
  // Room evidence from elsewhere (a hand-made map, another sensor): the cell
  // is seen and its evidence gains weight * rooms.
  void AddEvidence(const cv::Point& cell, const RoomVector& rooms, double weight = 1.0);

  // Privileged (oracle rows only, Policy::Grant): the room-type layer becomes
  // the ground truth: `room_at` (the true type at a plan point, -1 outside
  // rooms) on the observed cells, or on every cell with `unseen_too`; nothing
  // is predicted. The object and exploration layers stay the agent's own.
  // `seen_too` false: the observed cells keep the agent's own types (the
  // truth on the unseen ones only: a perfect inpainter).
  void SetRoomOracle(const std::function<int(const Eigen::Vector2d&)>& room_at, bool unseen_too, bool seen_too = true);
  bool room_oracle() const { return !oracle_.empty(); }

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  double cell() const { return config_.cell; }
  const Eigen::Vector2d& origin() const { return origin_; }
  cv::Point ToCell(const Eigen::Vector2d& p) const;
  bool InBounds(const cv::Point& c) const { return c.x >= 0 && c.y >= 0 && c.x < cols_ && c.y < rows_; }
  const EamConfig& config() const { return config_; }
  const EamStats& stats() const { return stats_; }
  cv::Rect known() const { return known_; }  // cells seen so far (bounding box)

  bool seen(const cv::Point& c) const { return seen_[Index(c)] != 0; }
  bool predicted(const cv::Point& c) const;
  // 0 unknown, 1 free, 2 obstacle (as last read from the occupancy map).
  uint8_t state(const cv::Point& c) const { return state_[Index(c)]; }
  // The room region of a seen cell (eam_regions; labels are renewed at each
  // SetOccupancy), 0 when none: a wall, unseen, or regions off.
  int region(const cv::Point& c) const { return region_[Index(c)]; }
  // The probability of object category k in the cell.
  double ObjectProbability(const cv::Point& c, api::ObjectCategory k) const;
  // The cell's room vector: its observed / propagated one if it has one, else
  // the prediction, else all zero. Sums to 1 when not zero.
  RoomVector Rooms(const cv::Point& c) const;
  // What the map believes of an unseen cell: false when nothing (a seen
  // cell, or one never inside an inpainter window); else the probability it
  // lies in a room (`floor`: the inpainter's, or the oracle's truth, 0 or 1)
  // and the room vector if it does (sums to 1, or all zero with floor 0).
  bool UnseenBelief(const cv::Point& c, RoomVector* rooms, double* floor) const;
  // argmax of Rooms, -1 when none.
  int RoomType(const cv::Point& c) const;
  // The mean room vector of the cells within `radius` m of a frontier's cells
  // (cells of `frame`, the map the frontiers were found on).
  RoomVector FrontierRooms(const Frontier& frontier, const MapFrame& frame, double radius = 1.0) const;
  // The frontiers the policy plans over now (cells of `frame`): kept with
  // their room attribute for the exported map (pictures, the MHR prompts).
  void SetFrontiers(const std::vector<Frontier>& frontiers, const MapFrame& frame);
  // The room-type layer for scoring and pictures (with seen_prediction, the
  // observed types alone too: observed_type, the inpainter's input).
  RoomTypeMap Export() const;
  // The last frame's scene description C_t (for logs and pictures).
  const std::string& last_description() const { return last_description_; }

 private:
  size_t Index(const cv::Point& c) const { return static_cast<size_t>(c.y) * cols_ + c.x; }
  const float* Observed(size_t i) const { return room_.data() + i * kRooms; }
  std::vector<double> Classify(const std::vector<std::string>& objects);
  // A seen cell's observed room vector (its propagated evidence, with its
  // region's answer): false when it has none.
  // With `model`, fused with the model's answer at the last call
  // (seen_prediction); without, the observation alone (the inpainter's input).
  bool ObservedRooms(size_t i, float* out, bool model = true) const;
  // The model's answer on seen cell i at its last call, null when none.
  const float* SeenAnswer(size_t i) const;
  // A cell just given evidence: its room vector is the evidence normalised.
  void ResetRoomFromEvidence(size_t i);
  // Observe's parts: the view fan, the object layer, the room layer (from
  // the pixels, or from the objects' descriptions).
  bool ObserveView(const api::Observation& o, const api::SensorSpec& s, std::vector<size_t>* view,
                   std::vector<size_t>* write);
  void ObserveObjects(const api::Observation& o, const api::SensorSpec& s, const std::vector<Detection>& detections,
                      const std::vector<size_t>& view);
  void WriteFrameRooms(const api::Observation& o, const std::vector<size_t>& write);
  void WriteDescribedRooms(const std::vector<Detection>& detections, const Eigen::Vector2d& eye,
                           const std::vector<size_t>& write);

  EamConfig config_;
  std::shared_ptr<const RoomClassifier> classifier_;
  std::shared_ptr<const diffusion::Inpainter> inpainter_;
  Eigen::Vector2d origin_;
  int rows_ = 0, cols_ = 0;
  std::vector<uint8_t> seen_, state_;
  std::vector<uint8_t> tall_;         // 1: a depth point at wall height seen in the cell
  std::vector<uint8_t> narrow_;       // 1: a free cell in a doorway or passage (from SetOccupancy)
  std::vector<int> region_;           // per cell: its region (> 0) from SetOccupancy, 0 none (a wall, unseen, not yet read)
  int regions_ = 0;                   // region labels handed out so far
  std::vector<int> region_class_;     // per cell: index into region_rooms_ of its region's answer, -1 none
  std::vector<RoomVector> region_rooms_;
  // The regions' own object lists classified (after each propagation).
  void ClassifyRegions(const cv::Rect& rect, const cv::Mat& region_of_cell);
  // SetOccupancy's regions on `rect` (state_ read): region_, region_of_cell_.
  void SplitRegions(const cv::Rect& rect);
  cv::Rect region_rect_;
  cv::Mat region_of_cell_;            // CV_32S over region_rect_: every cell's region (walls: the nearest core's)
  // The region an object at p belongs to: that of the first cell in a region
  // on the way from p toward the eye (the face the camera saw), 0 if none.
  int RegionOf(const Eigen::Vector2d& p, const Eigen::Vector2d& eye) const;
  std::vector<float> evidence_;       // summed weighted frame vectors
  std::vector<float> room_;           // propagated; sums to at most 1 (the mass is a confidence; 0 = none)
  std::vector<float> pred_, pred_conf_, pred_floor_;
  std::vector<float> seen_pred_, seen_pred_floor_;  // the model's answer on cells seen at its call (floor -1: none)
  std::vector<float> objects_;        // log-odds above the prior
  std::vector<int8_t> oracle_;        // the true room type per cell (SetRoomOracle); empty: none
  bool oracle_unseen_ = false, oracle_seen_ = true;
  cv::Rect known_;
  EamStats stats_;
  int last_predict_frame_ = 0;  // the episode start counts as a call: the first comes diffusion_min_gap frames in at the earliest
  int last_propagate_frame_ = 0;
  int last_robot_room_ = -1;
  std::map<std::string, std::vector<double>> cache_;
  std::vector<RoomTypeMap::FrontierMark> frontiers_;
  std::string last_description_;
};

}  // namespace zsn::agent::eam
