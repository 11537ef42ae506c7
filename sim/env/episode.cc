#include "sim/env/episode.h"

#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "core/rng.h"
#include "core/error.h"
#include "sim/env/scene_model.h"

namespace zsn::sim {
namespace {

using nlohmann::json;

}  // namespace

std::string EpisodeToJsonLine(const Episode& e) {
  json goals = json::array();
  for (const GoalInstance& g : e.goals) {
    json vps = json::array();
    for (const auto& [x, y] : g.view_points) vps.push_back({x, y});
    goals.push_back({{"instance_id", g.instance_id}, {"position", {g.x, g.y}}, {"view_points", vps}});
  }
  const json j = {{"episode_id", e.id},
                  {"scene", e.scene},
                  {"start", {{"x", e.start.x}, {"y", e.start.y}, {"yaw", e.start.yaw}}},
                  {"target", std::string(api::ObjectCategoryName(e.target))},
                  {"goals", goals},
                  {"d0", e.d0},
                  {"start_room", e.start_room}};
  return j.dump();
}

Episode EpisodeFromJsonLine(const std::string& line, const std::string& where) {
  Episode e;
  try {
    const json j = json::parse(line);
    for (const auto& item : j.items()) {
      static const std::set<std::string> keys = {"episode_id", "scene", "start", "target", "goals", "d0", "start_room"};
      if (!keys.count(item.key())) throw FormatError(where + ": unknown key '" + item.key() + "'");
    }
    e.id = j.at("episode_id").get<std::string>();
    e.scene = j.at("scene").get<std::string>();
    api::CheckInsidePath(e.scene, where + ": scene");
    e.start = {j.at("start").at("x").get<double>(), j.at("start").at("y").get<double>(),
               j.at("start").at("yaw").get<double>()};
    const std::string t = j.at("target").get<std::string>();
    const auto c = api::ObjectCategoryFromName(t);
    if (!c) throw FormatError(where + ": target: unknown object category '" + t + "'");
    e.target = *c;
    for (const json& g : j.at("goals")) {
      GoalInstance gi;
      gi.instance_id = g.at("instance_id").get<int>();
      gi.x = g.at("position").at(0).get<double>();
      gi.y = g.at("position").at(1).get<double>();
      for (const json& v : g.at("view_points")) gi.view_points.push_back({v.at(0).get<double>(), v.at(1).get<double>()});
      e.goals.push_back(std::move(gi));
    }
    e.d0 = j.at("d0").get<double>();
    e.start_room = j.at("start_room").get<std::string>();
  } catch (const json::exception& ex) {
    throw FormatError(where + ": " + ex.what());
  }
  return e;
}

std::string Gzip(const std::string& text, const std::string& where) {
  // A fixed header (no name, no time): the same text gives the same bytes.
  z_stream zs{};
  if (deflateInit2(&zs, 9, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) throw IoError(where + ": zlib init failed");
  std::string out(deflateBound(&zs, text.size()) + 64, '\0');
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  zs.avail_in = static_cast<uInt>(text.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&zs, Z_FINISH);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  if (rc != Z_STREAM_END) throw IoError(where + ": gzip compression failed");
  return out;
}

std::string Gunzip(const std::string& gz_bytes, const std::string& where, size_t max_text) {
  z_stream z{};
  if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) throw Error(where + ": zlib would not start");
  std::string text;
  char buf[65536];
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(gz_bytes.data()));
  z.avail_in = static_cast<uInt>(gz_bytes.size());
  int rc = Z_OK;
  while (rc != Z_STREAM_END) {
    z.next_out = reinterpret_cast<Bytef*>(buf);
    z.avail_out = sizeof buf;
    rc = inflate(&z, Z_NO_FLUSH);
    if (rc != Z_OK && rc != Z_STREAM_END) break;
    text.append(buf, sizeof buf - z.avail_out);
    if (text.size() > max_text) {
      inflateEnd(&z);
      throw FormatError(where + ": decompresses to more than " + std::to_string(max_text >> 20) +
                        " MiB (a gzip bomb, or not a file of episodes)");
    }
    if (rc == Z_OK && z.avail_in == 0 && z.avail_out != 0) break;  // input used up before the stream's end
  }
  inflateEnd(&z);
  if (rc != Z_STREAM_END) {
    throw FormatError(where + (gz_bytes.empty() ? ": empty, not a gzip file" : ": not a readable gzip file (or cut short)"));
  }
  return text;
}

void WriteEpisodes(const std::string& path, const std::vector<Episode>& episodes) {
  std::string text;
  for (const Episode& e : episodes) text += EpisodeToJsonLine(e) + "\n";
  api::WriteFileAtomic(path, Gzip(text, path));
}

std::vector<Episode> ReadEpisodes(const std::string& path) { return ParseEpisodes(api::ReadFile(path), path); }

std::vector<Episode> ParseEpisodes(const std::string& gz_bytes, const std::string& where, size_t max_text) {
  const std::string text = Gunzip(gz_bytes, where, max_text);
  std::vector<Episode> out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    out.push_back(EpisodeFromJsonLine(line, where + ":" + std::to_string(number)));
  }
  return out;
}

std::vector<Episode> MakeEpisodes(const SceneModel& scene, const std::string& scene_ref, const EpisodeSpec& spec) {
  const NavGrid& nav = scene.nav();
  const std::vector<api::ObjectCategory> wanted = spec.targets.empty() ? api::Hm3dTargets() : spec.targets;
  // Targets present with view points.
  std::vector<api::ObjectCategory> present;
  for (api::ObjectCategory c : wanted) {
    for (int id : nav.Instances(c)) {
      if (!nav.ViewPoints(id).empty()) {
        present.push_back(c);
        break;
      }
    }
  }
  std::vector<Episode> out;
  if (present.empty()) return out;
  // Starts: the main navigable region.
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(nav.navigable(), labels, stats, centroids, 8, CV_32S);
  int main = 0;
  for (int l = 1; l < n; ++l) {
    if (main == 0 || stats.at<int>(l, cv::CC_STAT_AREA) > stats.at<int>(main, cv::CC_STAT_AREA)) main = l;
  }
  std::vector<cv::Point> starts;
  if (main > 0) cv::findNonZero(labels == main, starts);
  if (starts.empty()) return out;
  // For each target, the start cells whose d0 is in range; targets without any drop out.
  std::vector<api::ObjectCategory> feasible;
  std::vector<std::vector<cv::Point>> eligible;
  for (api::ObjectCategory t : present) {
    const cv::Mat& field = nav.GeodesicField(t);
    std::vector<cv::Point> cells;
    for (const cv::Point& c : starts) {
      const double d0 = field.at<float>(c);
      if (std::isfinite(d0) && d0 >= spec.min_d0 && d0 <= spec.max_d0) cells.push_back(c);
    }
    if (cells.empty()) continue;
    feasible.push_back(t);
    eligible.push_back(std::move(cells));
  }
  if (feasible.empty()) return out;
  uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : scene.layout().name) h = (h ^ c) * 1099511628211ULL;
  Rng rng(spec.seed ^ h);
  for (int k = 0; k < spec.per_scene; ++k) {
    const size_t ti = static_cast<size_t>(rng.Int(0, static_cast<int>(feasible.size()) - 1));
    const api::ObjectCategory target = feasible[ti];
    const std::vector<cv::Point>& cells = eligible[ti];
    const cv::Point c = cells[static_cast<size_t>(rng.Int(0, static_cast<int>(cells.size()) - 1))];
    Episode e;
    e.id = scene.layout().name + ":" + std::to_string(k);
    e.scene = scene_ref;
    const scenes::Vec2 p = nav.spec().Center(c.x, c.y);
    e.start = {p.x(), p.y(), rng.Uniform(-M_PI, M_PI)};
    e.target = target;
    e.d0 = nav.GeodesicField(target).at<float>(c);
    const int room = nav.room_type().at<int>(c);
    e.start_room = room >= 0 ? std::string(api::RoomTypeName(static_cast<api::RoomType>(room))) : "";
    for (int id : nav.Instances(target)) {
      GoalInstance g;
      g.instance_id = id;
      for (const scenes::ObjectInstance& o : scene.layout().objects) {
        if (o.id == id) {
          g.x = o.position.x();
          g.y = o.position.y();
        }
      }
      for (const cv::Point& v : nav.ViewPoints(id)) {
        const scenes::Vec2 q = nav.spec().Center(v.x, v.y);
        g.view_points.push_back({q.x(), q.y()});
      }
      if (!g.view_points.empty()) e.goals.push_back(std::move(g));
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace zsn::sim
