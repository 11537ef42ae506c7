#include "agent/diffusion/training/plan_pairs.h"

#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/file_io.h"

namespace zsn::agent::diffusion {
namespace {

constexpr const char* kHeader = "zsonbench-inpainter-pairs 1";

}  // namespace

void WritePlanPairs(const std::string& path, const std::vector<ObservedPlan>& pairs) {
  std::string out = std::string(kHeader) + "\n";
  for (const ObservedPlan& p : pairs) {
    if (p.observed.size != p.plan.size || p.plan.size < 1 || p.plan.size > 255) {
      throw Error("WritePlanPairs: pair " + p.plan.name + " has grids of different or unsupported sizes");
    }
    std::string name = p.plan.name;
    for (char& c : name) c = c == '\n' ? ' ' : c;
    out += name + "\n";
    out += static_cast<char>(p.plan.size);
    out.append(p.observed.cells.begin(), p.observed.cells.end());
    out.append(p.plan.cells.begin(), p.plan.cells.end());
  }
  api::WriteFileAtomic(path, out);
}

std::vector<ObservedPlan> ReadPlanPairs(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read inpainter pairs " + path);
  std::string line;
  if (!std::getline(in, line) || line != kHeader) throw FormatError(path + ": not an inpainter pairs file (bad header)");
  std::vector<ObservedPlan> pairs;
  while (std::getline(in, line)) {
    const int size = in.get();
    if (size <= 0) throw FormatError(path + ": pair " + line + " is truncated");
    ObservedPlan p;
    p.observed = PlanGrid(size, kUnknown);
    p.plan = PlanGrid(size, kOutside);
    p.observed.name = p.plan.name = line;
    const std::streamsize n = static_cast<std::streamsize>(size) * size;
    in.read(reinterpret_cast<char*>(p.observed.cells.data()), n);
    in.read(reinterpret_cast<char*>(p.plan.cells.data()), n);
    if (in.gcount() != n) throw FormatError(path + ": pair " + line + " is truncated");
    CheckGrid(p.observed, size, /*allow_unknown=*/true, path + ": observation of " + line);
    CheckGrid(p.plan, size, /*allow_unknown=*/false, path + ": plan of " + line);
    pairs.push_back(std::move(p));
  }
  return pairs;
}

}  // namespace zsn::agent::diffusion
