#include "scenes/dataset/batch_import.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "scenes/r2v/r2v_importer.h"
#include "scenes/layout/file_io.h"
#include "scenes/layout/layout_json.h"
#include "scenes/rplan/rplan_importer.h"
#include "core/error.h"

namespace zsn::scenes {

int ImportReport::imported() const {
  return static_cast<int>(std::count_if(rows.begin(), rows.end(), [](const ImportRow& r) { return r.status == "imported"; }));
}
int ImportReport::rejected() const {
  return static_cast<int>(std::count_if(rows.begin(), rows.end(), [](const ImportRow& r) { return r.status == "rejected"; }));
}
int ImportReport::errors() const {
  return static_cast<int>(std::count_if(rows.begin(), rows.end(), [](const ImportRow& r) { return r.status == "error"; }));
}

std::string ImportReport::Csv() const {
  std::ostringstream out;
  out << "plan,status,reason\n";
  for (const ImportRow& r : rows) out << CsvField(r.plan) << ',' << r.status << ',' << CsvField(r.reason) << '\n';
  return out.str();
}

std::string ImportReport::Summary() const {
  std::ostringstream out;
  const int n = static_cast<int>(rows.size());
  out << source << ": " << n << " plans read, " << imported() << " imported ("
      << (n ? 100.0 * imported() / n : 0.0) << "%), " << rejected() << " rejected, " << errors()
      << " unreadable\n";
  // Rejection reasons by their first words.
  std::vector<std::pair<std::string, int>> reasons;
  for (const ImportRow& r : rows) {
    if (r.status != "rejected") continue;  // unreadable files are counted above
    std::string key = r.reason.substr(0, std::min(r.reason.find(':'), r.reason.find(" (")));
    if (key.rfind("open walls", 0) == 0) key = "open walls";
    if (r.reason.rfind("unreachable rooms (geometry)", 0) == 0) key = "unreachable rooms (geometry)";
    auto it = std::find_if(reasons.begin(), reasons.end(), [&](const auto& p) { return p.first == key; });
    if (it == reasons.end()) reasons.push_back({key, 1});
    else ++it->second;
  }
  std::sort(reasons.begin(), reasons.end(), [](const auto& a, const auto& b) { return a.second > b.second || (a.second == b.second && a.first < b.first); });
  for (const auto& [key, count] : reasons) out << "  rejected " << count << ": " << key << "\n";
  if (layouts.empty()) return out.str();
  std::vector<double> areas, rooms;
  int added = 0, with_added = 0, multi_floor = 0;
  for (const ImportRow& r : rows) {
    if (r.status != "imported") continue;
    added += r.added_doors;
    with_added += r.added_doors > 0;
    multi_floor += r.dropped_rooms > 0;
  }
  for (const Layout& l : layouts) {
    areas.push_back(FloorArea(l));
    rooms.push_back(static_cast<double>(l.rooms.size()));
  }
  auto quantile = [](std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<size_t>(q * (v.size() - 1))];
  };
  out.precision(3);
  out << "  floor area m2: min " << quantile(areas, 0) << ", p10 " << quantile(areas, 0.1) << ", median "
      << quantile(areas, 0.5) << ", p90 " << quantile(areas, 0.9) << ", max " << quantile(areas, 1) << "\n";
  out << "  rooms per house: min " << quantile(rooms, 0) << ", median " << quantile(rooms, 0.5) << ", max "
      << quantile(rooms, 1) << "\n";
  if (source == "r2v") {
    out << "  inferred doors: " << added << " in " << with_added << " houses; other floors of multi-storey plans left out in "
        << multi_floor << " houses\n";
  }
  return out.str();
}

std::vector<std::string> ListPlans(const std::string& source, const std::string& root) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(root)) throw IoError(root + ": no such folder of " + source + " plans");
  std::vector<std::string> out;
  const std::string ext = source == "r2v" ? ".txt" : source == "layouts" ? ".layout.json" : ".json";
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string file = e.path().filename().string();
    if (!e.is_regular_file() || file.size() <= ext.size() || file.compare(file.size() - ext.size(), ext.size(), ext) != 0) {
      continue;
    }
    if (e.path().filename() == "list.txt") continue;
    out.push_back(fs::relative(e.path(), root).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string PlanName(const std::string& source, const std::string& relative) {
  std::string name = std::filesystem::path(relative).replace_extension().string();
  if (source == "layouts" && std::filesystem::path(name).extension() == ".layout") {
    name = std::filesystem::path(name).replace_extension().string();
  }
  std::replace(name.begin(), name.end(), '/', '-');
  return source + "-" + name;
}

ImportReport ImportPlans(const std::string& source, const std::string& root,
                         const std::vector<std::string>& relative, const HouseCheck& check) {
  if (source != "r2v" && source != "rplan" && source != "layouts") {
    throw Error("unknown plan source '" + source + "' (wanted r2v, rplan or layouts)");
  }
  ImportReport report;
  report.source = source;
  for (const std::string& rel : relative) {
    const std::string path = (std::filesystem::path(root) / rel).string();
    ImportRow row{rel, "", ""};
    try {
      ImportOutcome out;
      if (source == "layouts") {  // a house in zsonbench's own format: read and validated as it is
        out.layout = ReadLayoutFile(path);
        out.layout.name = PlanName(source, rel);
        out.layout.source_id = rel;
        out.ok = true;
      } else {
        out = source == "r2v" ? ImportR2vFile(path, PlanName(source, rel)) : ImportRplanFile(path, PlanName(source, rel));
      }
      row.status = out.ok ? "imported" : "rejected";
      row.reason = out.reason;
      row.added_doors = out.added_doors;
      row.dropped_rooms = out.dropped_rooms;
      if (out.ok && check) {
        HouseMeshOptions bare;
        bare.ceilings = false;
        row.reason = check(out.layout, BuildHouseMesh(out.layout, bare));
        if (!row.reason.empty()) row.status = "rejected";
      }
      if (row.status == "imported") report.layouts.push_back(out.layout);
    } catch (const Error& e) {
      row.status = "error";
      row.reason = e.what();
    }
    report.rows.push_back(row);
  }
  return report;
}

}  // namespace zsn::scenes
