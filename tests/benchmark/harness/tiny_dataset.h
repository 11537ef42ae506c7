// The harness tests' data set: two small procedural houses with box
// furniture ("tiny"), two episodes each in episodes.jsonl.gz, and bad.jsonl.gz
// (the same with one episode off the floor), under `cache`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenes/dataset/recipe.h"
#include "sim/env/episode.h"
#include "sim/env/scene_model.h"

namespace zsn::bench::testdata {

inline void MakeTinyDataset(const std::filesystem::path& cache) {
  scenes::Recipe r;
  r.name = "tiny";
  r.source = "procgen";
  r.seed = 2;
  r.count = 2;
  r.models = false;  // boxes: fast
  scenes::BuildOptions o;
  o.cache_dir = cache.string();
  scenes::BuildDataset(r, o);
  std::vector<sim::Episode> all;
  for (const char* name : {"tiny-0", "tiny-1"}) {
    const auto scene = sim::SceneModel::Load((cache / "tiny" / (std::string(name) + ".scene.json")).string());
    sim::EpisodeSpec spec;
    spec.per_scene = 2;
    spec.seed = 3;
    auto eps = sim::MakeEpisodes(*scene, std::string(name) + ".scene.json", spec);
    all.insert(all.end(), eps.begin(), eps.end());
  }
  sim::WriteEpisodes((cache / "tiny" / "episodes.jsonl.gz").string(), all);
  // The same with one episode that cannot start (off the floor): its row fails, the rest run.
  std::vector<sim::Episode> bad = all;
  bad[1].start.x = -50.0;
  sim::WriteEpisodes((cache / "tiny" / "bad.jsonl.gz").string(), bad);
}

}  // namespace zsn::bench::testdata
