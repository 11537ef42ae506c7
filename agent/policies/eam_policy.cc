#include "agent/policies/eam_policy.h"

#include <map>
#include <mutex>

#include "agent/diffusion/model.h"
#include "agent/eam/eam.h"
#include "agent/eam/room_classifiers.h"
#include "agent/policies/frontier_policy.h"
#include "agent/sbert/bert.h"
#include "sim/api/error.h"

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

std::vector<ParamSpec> EamFrontierParams() {
  std::vector<ParamSpec> p = LoopParams();
  p.push_back({"switch_margin", kSwitchMargin, "m: another frontier must be this much cheaper to replace the current one"});
  p.push_back({"turn_cost", kTurnCost, "m added per 30-degree turn needed to set off toward a frontier"});
  for (const ParamSpec& s : EamParams()) p.push_back(s);
  return p;
}

}  // namespace

const std::vector<ParamSpec>& EamParams() {
  static const std::vector<ParamSpec> p = [] {
    const eam::EamConfig d;
    return std::vector<ParamSpec>{
        {"room_classifier", "sbert", "what classifies a frame's objects: sbert, sbert-base, naive-bayes, reasoner, visual"},
        {"sbert_model", "agent/sbert/models/rooms", "checkpoint of the fine-tuned encoder (room_classifier=sbert)"},
        {"sbert_base_model", "agent/sbert/models/base", "checkpoint of the base encoder (room_classifier=sbert-base)"},
        {"naive_bayes_model", "agent/sbert/models/naive_bayes.json", "counts of the naive Bayes classifier"},
        {"visual_model", "agent/eam/models/visual_room", "weights of the frame classifier (room_classifier=visual)"},
        {"eam_cell", d.cell, "m: the EAM's cell (a multiple of the occupancy map's 0.1 m)"},
        {"eam_write_range", d.write_range, "m from the camera within which a frame's room vector is written"},
        {"eam_local_radius", d.local_radius, "m: > 0: each detected object's room from the objects this near it (0: the frame's C_t)"},
        {"eam_regions", d.regions ? 1 : 0, "1: describe a frame's objects room region by region (free space split at doorways) and write each on its region; 0: the frame's C_t everywhere"},
        {"eam_region_clearance", d.region_clearance, "m: free cells this far from obstacles are region cores (eam_regions)"},
        {"eam_region_weight", d.region_weight, "weight of a region's whole object list against a cell's own evidence (0: off)"},
        {"eam_region_min_logodds", d.region_min_logodds, "object-layer log-odds above the prior for an object to be in its region's list"},
        {"eam_object_radius", d.object_radius, "m: the frame's vector is written around its detected objects (0: on the whole view)"},
        {"eam_min_score", d.min_score, "detections below this score are left out of the scene description"},
        {"eam_classify_every", d.classify_every, "frames between classifications"},
        {"eam_alpha", d.alpha, "propagation: weight of the neighbours"},
        {"eam_iterations", d.iterations, "propagation sweeps each time it runs"},
        {"eam_propagate_every", d.propagate_every, "frames between propagations"},
        {"eam_door_clearance", d.door_clearance, "m: a free cell with obstacles this near on both sides (along x or y) is narrow (a doorway)"},
        {"eam_door_weight", d.door_weight, "propagation weight of edges at narrow cells, relative to 1"},
        {"diffusion", 1, "1: inpaint the unseen room types with the floor-plan model; 0: observed layer only"},
        {"diffusion_model", "agent/diffusion/models/floorplan-eam",
         "the floor-plan model's directory (floorplan-eam: fine-tuned on the EAM's own maps; floorplan: on plans only)"},
        {"diffusion_every", d.diffusion_every, "frames between inpainter calls (0: on room changes only)"},
        {"diffusion_min_gap", d.diffusion_min_gap, "frames at least between two inpainter calls"},
        {"diffusion_steps", 5, "DDIM steps of one call"},
        {"diffusion_samples", 4, "plans sampled and averaged in one call"},
        {"diffusion_repaint", 1, "1: RePaint's replacement of the observed cells at every step; 0: the conditional U-Net alone"},
        {"eam_min_floor", d.min_floor, "a predicted cell must be a room with this probability"},
        {"eam_wall_thin", d.wall.thin, "cells: an obstacle run at most this thick across is a wall for the inpainter..."},
        {"eam_wall_run", d.wall.long_run, "cells: ...when at least this long along"},
        {"eam_wall_tall", d.wall.tall ? 1 : 0, "1: an obstacle seen at wall height (2.1-2.35 m) is a wall for the inpainter"},
    };
  }();
  return p;
}

eam::WallRule WallRuleFrom(const Params& params, const std::vector<ParamSpec>& specs) {
  eam::WallRule w;
  w.thin = static_cast<int>(Param(params, specs, "eam_wall_thin"));
  w.long_run = static_cast<int>(Param(params, specs, "eam_wall_run"));
  w.tall = Param(params, specs, "eam_wall_tall") != 0.0;
  if (w.thin < 1 || w.long_run < 1) throw Error("eam_wall_thin and eam_wall_run must be >= 1");
  return w;
}

EamFactory EamFactoryFrom(const Params& params, const std::vector<ParamSpec>& specs) {
  eam::EamConfig c;
  c.cell = Param(params, specs, "eam_cell");
  c.write_range = Param(params, specs, "eam_write_range");
  c.min_score = Param(params, specs, "eam_min_score");
  c.object_radius = Param(params, specs, "eam_object_radius");
  c.regions = Param(params, specs, "eam_regions") != 0.0;
  c.region_clearance = Param(params, specs, "eam_region_clearance");
  c.region_weight = Param(params, specs, "eam_region_weight");
  c.region_min_logodds = Param(params, specs, "eam_region_min_logodds");
  c.local_radius = Param(params, specs, "eam_local_radius");
  c.classify_every = static_cast<int>(Param(params, specs, "eam_classify_every"));
  c.alpha = Param(params, specs, "eam_alpha");
  c.iterations = static_cast<int>(Param(params, specs, "eam_iterations"));
  c.propagate_every = static_cast<int>(Param(params, specs, "eam_propagate_every"));
  c.door_clearance = Param(params, specs, "eam_door_clearance");
  c.door_weight = Param(params, specs, "eam_door_weight");
  c.diffusion = Param(params, specs, "diffusion") != 0.0;
  c.diffusion_every = static_cast<int>(Param(params, specs, "diffusion_every"));
  c.diffusion_min_gap = static_cast<int>(Param(params, specs, "diffusion_min_gap"));
  c.min_floor = Param(params, specs, "eam_min_floor");
  c.wall = WallRuleFrom(params, specs);
  eam::ClassifierPaths paths;
  paths.sbert = TextParam(params, specs, "sbert_model");
  paths.sbert_base = TextParam(params, specs, "sbert_base_model");
  paths.naive_bayes = TextParam(params, specs, "naive_bayes_model");
  // The workers are the parallelism: torch runs one thread in each (a
  // process-wide setting, the same one the diffusion sampler uses).
  sbert::SetTorchThreads(1);
  paths.visual = TextParam(params, specs, "visual_model");
  const eam::RoomClassifier classifier = eam::LoadRoomClassifier(TextParam(params, specs, "room_classifier"), paths);
  std::shared_ptr<const diffusion::Inpainter> inpainter;
  if (c.diffusion) {
    diffusion::SamplerOptions o;
    o.steps = static_cast<int>(Param(params, specs, "diffusion_steps"));
    o.samples = static_cast<int>(Param(params, specs, "diffusion_samples"));
    o.replace_known = Param(params, specs, "diffusion_repaint") != 0.0;
    if (o.steps < 1 || o.samples < 1) throw Error("diffusion_steps and diffusion_samples must be >= 1");
    inpainter = diffusion::MakeDiffusionInpainter(LoadModel(TextParam(params, specs, "diffusion_model")), o);
  }
  return [c, classifier, inpainter](const OccupancyMap& map) {
    auto m = std::make_unique<eam::EnvironmentalAttributesMap>(map, c, classifier.scene, inpainter);
    m->SetVisualClassifier(classifier.visual);
    return m;
  };
}

void RegisterEamPolicies(PolicyRegistry& registry) {
  registry.Add({"eam-frontier",
                "nearest frontier, keeping the Environmental Attributes Map (scored: SUC, EPP); explore_only=1 for "
                "the EAM's validation",
                EamFrontierParams(), [](const Params& p) {
                  const std::vector<ParamSpec> specs = EamFrontierParams();
                  return MakeNavigationLoop(LoopConfigFrom(p),
                                            MakeNearestFrontierSelector(Param(p, specs, "switch_margin"),
                                                                        Param(p, specs, "turn_cost")),
                                            nullptr, EamFactoryFrom(p, specs));
                }});
}

}  // namespace zsn::agent
