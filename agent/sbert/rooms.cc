#include "agent/sbert/rooms.h"

#include <algorithm>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace zsn::agent::sbert {

RoomData ReadRoomSamples(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(path + ": cannot read");
  RoomData data;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ":" + std::to_string(number);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception& e) {
      throw FormatError(where + ": not JSON: " + e.what());
    }
    if (!j.is_object() || !j.contains("room") || !j["room"].is_string()) throw FormatError(where + ": no \"room\" string");
    if (!j.contains("objects") || !j["objects"].is_array()) throw FormatError(where + ": no \"objects\" list");
    RoomSample s;
    s.label = j["room"].get<std::string>();
    for (const auto& o : j["objects"]) {
      if (!o.is_string()) throw FormatError(where + ": \"objects\" holds something that is not a string");
      s.objects.push_back(o.get<std::string>());
    }
    const auto type = api::RoomTypeFromMp3dLabel(s.label);
    if (!type) {
      ++data.unmapped[s.label];
      continue;
    }
    s.room = *type;
    data.samples.push_back(std::move(s));
  }
  return data;
}

std::string Describe(const std::vector<std::string>& objects) {
  const std::set<std::string> unique(objects.begin(), objects.end());
  std::string out;
  for (const std::string& o : unique) {
    if (o.empty()) continue;
    out += (out.empty() ? "" : ", ") + o;
  }
  return out;
}

}  // namespace zsn::agent::sbert
