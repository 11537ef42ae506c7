#include "agent/reasoning/prompts.h"

#include "core/shipped.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file_io.h"

namespace zsn::agent::reasoning {
namespace {

using nlohmann::json;

const char* const kFields[] = {"target", "candidates", "likely_rooms", "robot_room", "objects"};

std::string Fixed(double x, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string ObjectList(const std::vector<api::ObjectCategory>& objects) {
  std::string s;
  for (api::ObjectCategory k : objects) {
    if (!s.empty()) s += ", ";
    s += api::ObjectCategoryText(k);
  }
  return s.empty() ? "nothing recognised" : s;
}

// The room types of at least `least`, largest first (at most three), as
// "bathroom 0.62, hallway 0.20" (`digits` decimals, then `unit`).
std::string LargestRooms(const std::vector<double>& values, double least, int digits, const std::string& unit) {
  std::vector<int> order;
  for (int r = 0; r < static_cast<int>(values.size()); ++r) order.push_back(r);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return values[a] > values[b]; });
  std::string s;
  for (int i = 0; i < 3 && i < static_cast<int>(order.size()); ++i) {
    if (values[order[i]] < least) break;
    if (!s.empty()) s += ", ";
    s += std::string(api::RoomTypeText(static_cast<api::RoomType>(order[i]))) + " " + Fixed(values[order[i]], digits) + unit;
  }
  return s;
}

// "bathroom 0.62, hallway 0.20": the types of at least 10%, most likely first (at most three).
std::string RoomList(const std::vector<double>& rooms) {
  const std::string s = LargestRooms(rooms, 0.1, 2, "");
  return s.empty() ? "unknown" : s;
}

// "bathroom 6 m2, hallway 3 m2, 20 m2 unknown": the room types of at least
// 1 m^2 behind a frontier, largest first (at most three), then the unknown.
std::string AreaList(const std::vector<double>& area, double unknown) {
  std::string s = LargestRooms(area, 1.0, 0, " m2");
  if (unknown >= 1.0) s += (s.empty() ? "" : ", ") + Fixed(unknown, 0) + " m2 unknown";
  return s.empty() ? "nothing (a closed corner)" : s;
}

std::string CandidateLines(const Request& r) {
  std::string s;
  for (const Candidate& c : r.candidates) {
    s += "- ";
    switch (r.question) {
      case Question::kRooms:
      case Question::kClassify:
        s += "id " + std::to_string(c.id) + ": " + (c.room ? std::string(api::RoomTypeText(*c.room)) : "?");
        break;
      case Question::kFrontiers:
        s += "frontier " + std::to_string(c.id) + ": " + Fixed(c.path_length, 1) + " m away; rooms around it: " +
             RoomList(c.rooms) + "; objects seen near it: " + ObjectList(c.objects);
        if (!c.beyond.empty()) s += "; behind it: " + AreaList(c.beyond, c.beyond_unknown);
        break;
      case Question::kObjects:
        s += "object " + std::to_string(c.id) + ": " + ObjectList(c.objects) + ", " + Fixed(c.path_length, 1) + " m away";
        break;
      case Question::kChooseText:
        s += "frontier " + std::to_string(c.id) + ": " + Fixed(c.path_length, 1) + " m away; objects seen near it: " +
             ObjectList(c.objects);
        break;
    }
    s += "\n";
  }
  if (!s.empty()) s.pop_back();
  return s;
}

std::string Field(const Request& r, const std::string& name) {
  if (name == "target") return std::string(api::ObjectCategoryText(r.target));
  if (name == "candidates") return CandidateLines(r);
  if (name == "likely_rooms") {
    std::string s;
    for (size_t i = 0; i < r.likely_rooms.size(); ++i) {
      if (i > 0) s += i + 1 == r.likely_rooms.size() ? " or a " : ", a ";
      s += api::RoomTypeText(r.likely_rooms[i]);
    }
    return s.empty() ? "room of any type" : s;
  }
  if (name == "robot_room") return r.robot_room ? std::string(api::RoomTypeText(*r.robot_room)) : "a room of unknown type";
  if (name == "objects") return ObjectList(r.objects);
  return "";
}

void CheckFields(const std::string& text, const std::string& where) {
  size_t at = 0;
  while ((at = text.find("{{", at)) != std::string::npos) {
    const size_t end = text.find("}}", at);
    if (end == std::string::npos) throw FormatError(where + ": '{{' without '}}'");
    const std::string name = text.substr(at + 2, end - at - 2);
    bool known = false;
    for (const char* f : kFields) known |= name == f;
    if (!known) throw FormatError(where + ": unknown field {{" + name + "}}");
    at = end + 2;
  }
}

std::string Trimmed(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

}  // namespace

const char* QuestionName(Question q) {
  switch (q) {
    case Question::kRooms: return "rooms";
    case Question::kFrontiers: return "frontiers";
    case Question::kObjects: return "objects";
    case Question::kClassify: return "classify";
    case Question::kChooseText: return "choose_text";
  }
  return "?";
}

std::vector<int> CandidateIds(const Request& request) {
  std::vector<int> ids;
  for (const Candidate& c : request.candidates) ids.push_back(c.id);
  return ids;
}

std::vector<Candidate> RoomCandidates() {
  std::vector<Candidate> candidates;
  for (api::RoomType r : api::AllRoomTypes()) {
    Candidate c;
    c.id = static_cast<int>(r);
    c.room = r;
    candidates.push_back(c);
  }
  return candidates;
}

PromptSet PromptSet::Load(const std::string& asked) {
  const std::string dir = api::ShippedPath(asked);
  PromptSet p;
  p.system = api::ReadFile(dir + "/system.txt");
  for (Question q : {Question::kRooms, Question::kFrontiers, Question::kObjects, Question::kClassify,
                     Question::kChooseText}) {
    const std::string path = dir + "/" + QuestionName(q) + ".txt";
    std::string text = api::ReadFile(path);
    CheckFields(text, path);
    p.templates[q] = std::move(text);
  }
  return p;
}

std::string RenderPrompt(const PromptSet& prompts, const Request& request) {
  const auto it = prompts.templates.find(request.question);
  if (it == prompts.templates.end()) throw Error(std::string("no prompt for the question ") + QuestionName(request.question));
  const std::string& t = it->second;
  std::string out;
  size_t at = 0;
  while (true) {
    const size_t open = t.find("{{", at);
    if (open == std::string::npos) break;
    const size_t close = t.find("}}", open);
    out += t.substr(at, open - at);
    out += Field(request, t.substr(open + 2, close - open - 2));
    at = close + 2;
  }
  out += t.substr(at);
  return Trimmed(out);
}

std::optional<Reply> ParseReply(const std::string& content, const Request& request, std::string* error) {
  std::string text = Trimmed(content);
  if (text.rfind("```", 0) == 0) {
    // One fence: ```json ... ```
    const size_t first_line = text.find('\n');
    const size_t close = text.rfind("```");
    if (first_line == std::string::npos || close <= first_line) {
      *error = "an unclosed ``` fence";
      return std::nullopt;
    }
    text = Trimmed(text.substr(first_line + 1, close - first_line - 1));
  }
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception&) {
    *error = "not JSON";
    return std::nullopt;
  }
  if (!j.is_object()) {
    *error = "not a JSON object";
    return std::nullopt;
  }
  if (!j.contains("ranked") || !j["ranked"].is_array() || j["ranked"].empty()) {
    *error = "\"ranked\" is not a non-empty list";
    return std::nullopt;
  }
  const std::vector<int> ids = CandidateIds(request);
  const std::set<int> known(ids.begin(), ids.end());
  std::set<int> seen;
  Reply reply;
  for (const json& e : j["ranked"]) {
    if (!e.is_object() || !e.contains("id") || !e["id"].is_number_integer()) {
      *error = "a \"ranked\" entry without an integer \"id\"";
      return std::nullopt;
    }
    const int id = e["id"].get<int>();
    if (!known.count(id)) {
      *error = "id " + std::to_string(id) + " is not a candidate";
      return std::nullopt;
    }
    if (!seen.insert(id).second) {
      *error = "id " + std::to_string(id) + " ranked twice";
      return std::nullopt;
    }
    double score = 1.0 - static_cast<double>(reply.ranked.size()) / static_cast<double>(ids.size());
    if (e.contains("score")) {
      if (!e["score"].is_number() || !(e["score"].get<double>() >= 0.0 && e["score"].get<double>() <= 1.0)) {
        *error = "the score of id " + std::to_string(id) + " is not a number in [0, 1]";
        return std::nullopt;
      }
      score = e["score"].get<double>();
    }
    reply.ranked.push_back({id, score});
  }
  if (j.contains("reason")) {
    if (!j["reason"].is_string()) {
      *error = "\"reason\" is not a string";
      return std::nullopt;
    }
    reply.reason = j["reason"].get<std::string>();
  }
  return reply;
}

}  // namespace zsn::agent::reasoning
