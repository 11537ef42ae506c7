#include "agent/policies/eam_policy.h"

#include <map>
#include <mutex>

#include "agent/diffusion/model.h"
#include "agent/eam/eam.h"
#include "agent/eam/room_classifiers.h"
#include "agent/policies/frontier_policy.h"
#include "agent/policies/strategies.h"
#include "agent/sbert/bert.h"
#include "core/error.h"

namespace zsn::agent {
namespace {

std::shared_ptr<const diffusion::DiffusionModel> LoadModel(const std::string& dir) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const diffusion::DiffusionModel>> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = loaded.find(dir);
  if (it != loaded.end()) return it->second;
  std::shared_ptr<const diffusion::DiffusionModel> m = diffusion::DiffusionModel::Load(dir);
  loaded.emplace(dir, m);
  return m;
}

// What the EAM's flags fill: its config, and the inpainter's model and sampler.
struct EamSettings {
  eam::EamConfig eam;
  std::string diffusion_model = "agent/diffusion/models/floorplan-eam";
  int diffusion_steps = 1;
  int diffusion_samples = 4;
  bool diffusion_repaint = true;
};

const ParamTable<EamSettings>& EamTable() {
  static const ParamTable<EamSettings> t = [] {
    using S = EamSettings;
    ParamTable<S> t;
    auto e = [](auto field) { return [field](S& s) -> auto& { return s.eam.*field; }; };
    using C = eam::EamConfig;
    t.Field("eam_cell", e(&C::cell), "m: the EAM's cell (a multiple of the occupancy map's 0.1 m)")
        .Field("eam_write_range", e(&C::write_range), "m from the camera within which a frame's room vector is written")
        .Field("eam_local_radius", e(&C::local_radius),
               "m: > 0: each detected object's room from the objects this near it (0: the frame's C_t)")
        .Field("eam_regions", e(&C::regions),
               "1: describe a frame's objects room region by region (the space split at doorways by the walls alone) and "
               "write each on its region; 0: the frame's C_t everywhere")
        .Field("eam_region_clearance", e(&C::region_clearance),
               "m: cells this far from every wall are region cores (eam_regions)")
        .Field("eam_region_weight", e(&C::region_weight),
               "weight of a region's whole object list against a cell's own evidence (0: off)")
        .Field("eam_region_min_logodds", e(&C::region_min_logodds),
               "object-layer log-odds above the prior for an object to be in its region's list")
        .Field("eam_object_radius", e(&C::object_radius),
               "m: the frame's vector is written around its detected objects (0: on the whole view)")
        .Field("eam_min_score", e(&C::min_score), "detections below this score are left out of the scene description")
        .Field("eam_classify_every", e(&C::classify_every), "frames between classifications")
        .Field("eam_alpha", e(&C::alpha), "propagation: weight of the neighbours")
        .Field("eam_iterations", e(&C::iterations), "propagation sweeps each time it runs")
        .Field("eam_propagate_every", e(&C::propagate_every), "frames between propagations")
        .Field("eam_door_clearance", e(&C::door_clearance),
               "m: a free cell with obstacles this near on both sides (along x or y) is narrow (a doorway)")
        .Field("eam_door_weight", e(&C::door_weight), "propagation weight of edges at narrow cells, relative to 1")
        .Field("diffusion", e(&C::diffusion), "1: inpaint the unseen room types with the floor-plan model; 0: observed layer only")
        .Add("diffusion_model", &S::diffusion_model,
             "the floor-plan model's directory (floorplan-eam: fine-tuned on the EAM's own maps; floorplan: on plans only)")
        .Field("diffusion_every", e(&C::diffusion_every), "frames between inpainter calls (0: on room changes only)")
        .Field("diffusion_min_gap", e(&C::diffusion_min_gap), "frames at least between two inpainter calls")
        .Add("diffusion_steps", &S::diffusion_steps, "DDIM steps of one call")
        .Add("diffusion_samples", &S::diffusion_samples, "plans sampled and averaged in one call")
        .Add("diffusion_repaint", &S::diffusion_repaint,
             "1: RePaint's replacement of the observed cells at every step; 0: the conditional U-Net alone")
        .Field("eam_min_floor", e(&C::min_floor), "a predicted cell must be a room with this probability")
        .Field("eam_min_prediction", e(&C::min_prediction),
               "a predicted cell's type must have at least this share of its room vector (0: any)")
        .Field("eam_window_on_robot", e(&C::window_on_robot),
               "1: the inpainter's 16 m window centred on the robot; 0: on the seen part while it fits")
        .Field("eam_keep_beliefs", e(&C::keep_beliefs),
               "1: cells outside an inpainter call's window keep the last call's belief; 0: they lose it")
        .Field("eam_seen_prediction", e(&C::seen_prediction),
               "weight in [0, 1] of the inpainter's answer on the seen cells (its estimate of their true type) against "
               "the observed type; an untyped seen cell takes the answer (0: off)")
        .Field("eam_wall_thin", [](S& s) -> int& { return s.eam.wall.thin; },
               "cells: an obstacle run at most this thick across is a wall for the inpainter...")
        .Field("eam_wall_run", [](S& s) -> int& { return s.eam.wall.long_run; }, "cells: ...when at least this long along")
        .Field("eam_wall_tall", [](S& s) -> bool& { return s.eam.wall.tall; },
               "1: an obstacle seen at wall height (2.1-2.35 m) is a wall for the inpainter");
    return t;
  }();
  return t;
}

}  // namespace

std::vector<ParamSpec> EamParams() { return api::MergeSpecs(eam::RoomClassifierParams(), EamTable().Specs()); }

eam::WallRule WallRuleFrom(const Params& params, const std::vector<ParamSpec>& specs) {
  eam::WallRule w;
  w.thin = static_cast<int>(Param(params, specs, "eam_wall_thin"));
  w.long_run = static_cast<int>(Param(params, specs, "eam_wall_run"));
  w.tall = Param(params, specs, "eam_wall_tall") != 0.0;
  if (w.thin < 1 || w.long_run < 1) throw Error("eam_wall_thin and eam_wall_run must be >= 1");
  return w;
}

EamFactory EamFactoryFrom(const Params& given) {
  const EamSettings s = EamTable().Bind(given);
  const eam::EamConfig c = s.eam;
  if (c.wall.thin < 1 || c.wall.long_run < 1) throw Error("eam_wall_thin and eam_wall_run must be >= 1");
  // The workers are the parallelism: torch runs one thread in each (a
  // process-wide setting, the same one the diffusion sampler uses).
  sbert::SetTorchThreads(1);
  const std::shared_ptr<const eam::RoomClassifier> classifier = eam::LoadRoomClassifier(given);
  std::shared_ptr<const diffusion::Inpainter> inpainter;
  if (c.diffusion) {
    diffusion::SamplerOptions o;
    o.steps = s.diffusion_steps;
    o.samples = s.diffusion_samples;
    o.replace_known = s.diffusion_repaint;
    if (o.steps < 1 || o.samples < 1) throw Error("diffusion_steps and diffusion_samples must be >= 1");
    inpainter = diffusion::MakeDiffusionInpainter(LoadModel(s.diffusion_model), o);
  }
  return [c, classifier, inpainter](const OccupancyMap& map) {
    return std::make_unique<eam::EnvironmentalAttributesMap>(map, c, classifier, inpainter);
  };
}

// The strategy "eam-frontier" (zsn_part in CMakeLists.txt).
void RegisterEamStrategies(StrategyRegistry& registry) {
  registry.Add({"eam-frontier",
                "nearest frontier, keeping the Environmental Attributes Map (scored: SUC, EPP); explore_only=1 for "
                "the EAM's validation",
                true, NearestFrontierParams(), {}, [](const Params& p) {
                  return MakeNearestFrontierSelector(p.at("switch_margin").number(), p.at("turn_cost").number());
                }});
}

}  // namespace zsn::agent
