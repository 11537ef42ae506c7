// Batch import of real floor plans: every plan of a source folder through its
// importer, with a per-plan report (`plan,status,reason`): imported, rejected
// with the importer's reason, or skipped because the file does not parse.
// A bad plan never stops the batch.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "scenes/layout/layout.h"
#include "scenes/mesh/house_mesh.h"

namespace zsn::scenes {

struct ImportRow {
  std::string plan;    // path relative to the source folder
  std::string status;  // "imported", "rejected" or "error"
  std::string reason;  // empty when imported
  int added_doors = 0;    // doors the importer inferred (R2V)
  int dropped_rooms = 0;  // rooms of other floors left out (R2V)
};

struct ImportReport {
  std::string source;  // "r2v", "rplan", "layouts"
  std::vector<ImportRow> rows;
  std::vector<Layout> layouts;  // the imported houses, in row order
  int imported() const;
  int rejected() const;
  int errors() const;
  std::string Csv() const;      // header plan,status,reason
  std::string Summary() const;  // a few lines for the screen
};

// The plan files of a source under `root`, sorted: R2V `**/*.txt`, RPLAN `*.json`,
// layouts `**/*.layout.json`
// (list.txt excluded).
std::vector<std::string> ListPlans(const std::string& source, const std::string& root);

// A house name from a plan path: the relative path with '/' as '-', no extension.
std::string PlanName(const std::string& source, const std::string& relative);

// A check of a built house: empty when it passes, else why it is rejected.
// The geometric reachability check of sim/nav (sim::ReachProblem) is the one
// the commands pass; the house library cannot call it itself (sim depends on
// scenes, not the other way).
using HouseCheck = std::function<std::string(const Layout& layout, const HouseMesh& mesh)>;

// Imports `relative` paths under `root` with the source's importer. With a
// `check`, each imported house's bare structure (no furniture, no ceilings) is
// built and checked, and a house that fails is rejected with its reason.
ImportReport ImportPlans(const std::string& source, const std::string& root,
                         const std::vector<std::string>& relative, const HouseCheck& check = {});

}  // namespace zsn::scenes
