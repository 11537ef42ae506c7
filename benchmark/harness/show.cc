#include "benchmark/harness/show.h"

#include "benchmark/harness/runner.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "benchmark/harness/results.h"
#include "benchmark/harness/run_episode.h"
#include "benchmark/metrics/failure_reasons.h"
#include "scenes/dataset/recipe.h"
#include "scenes/layout/file_io.h"
#include "scenes/topdown/topdown.h"
#include "core/error.h"
#include "core/palette.h"
#include "sim/env/env.h"
#include "sim/env/episode.h"
#include "sim/env/scene_model.h"
#include "sim/render/renderer.h"

namespace zsn::bench {
namespace {

namespace fs = std::filesystem;

cv::Scalar RoomColour(int t) { return api::RoomTypeColour(t); }

// Ground truth / observed / observed + predicted, on the map's cells inside the house's bounds.
cv::Mat DrawRoomMaps(const agent::RoomTypeMap& m, const sim::NavGrid& nav, const std::vector<cv::Point2d>& path,
                     int step, const std::string& title) {
  const scenes::GridSpec& g = nav.spec();
  const Eigen::Vector2d lo(g.origin.x(), g.origin.y());
  const Eigen::Vector2d hi = lo + Eigen::Vector2d(g.cols * g.cell, g.rows * g.cell);
  const int c0 = std::max(0, static_cast<int>(std::floor((lo.x() - m.origin.x()) / m.cell)));
  const int r0 = std::max(0, static_cast<int>(std::floor((lo.y() - m.origin.y()) / m.cell)));
  const int c1 = std::min(m.cols, static_cast<int>(std::ceil((hi.x() - m.origin.x()) / m.cell)));
  const int r1 = std::min(m.rows, static_cast<int>(std::ceil((hi.y() - m.origin.y()) / m.cell)));
  if (c1 <= c0 || r1 <= r0) throw Error("show --eam: the room map does not overlap the house");
  const int px = 6;  // pixels per cell
  const int w = (c1 - c0) * px, h = (r1 - r0) * px, band = 44;
  cv::Mat out(h + band + 30, std::max(3 * w + 40, 560), CV_8UC3, cv::Scalar(255, 255, 255));
  const char* names[3] = {"ground truth", "EAM observed", "EAM + predicted"};
  std::set<int> types;  // for the legend
  for (int panel = 0; panel < 3; ++panel) {
    cv::Mat img = out(cv::Rect(10 + panel * (w + 10), band, w, h));
    for (int r = r0; r < r1; ++r) {
      for (int c = c0; c < c1; ++c) {
        const size_t i = static_cast<size_t>(r) * m.cols + c;
        const Eigen::Vector2d p = m.Center(r, c);
        const cv::Point tc = g.ToCell(scenes::Vec2(p.x(), p.y()));
        const int truth = g.InBounds(tc) ? nav.room_type().at<int32_t>(tc) : -1;
        cv::Scalar colour(255, 255, 255);
        if (panel == 0) {
          if (truth >= 0) colour = RoomColour(truth), types.insert(truth);
        } else if (m.observed[i]) {
          colour = m.type[i] >= 0 ? RoomColour(m.type[i]) : cv::Scalar(200, 200, 200);
        } else if (panel == 2 && m.predicted[i] && m.type[i] >= 0) {
          const cv::Scalar k = RoomColour(m.type[i]);
          colour = cv::Scalar(0.5 * k[0] + 127, 0.5 * k[1] + 127, 0.5 * k[2] + 127);  // paler: predicted
        }
        // Rows grow northwards: draw north up.
        const cv::Rect cell((c - c0) * px, (r1 - 1 - r) * px, px, px);
        cv::rectangle(img, cell, colour, cv::FILLED);
      }
    }
    auto to_px = [&](double x, double y) {
      return cv::Point(cvRound((x - m.origin.x()) / m.cell * px) - c0 * px, (r1 * px) - cvRound((y - m.origin.y()) / m.cell * px));
    };
    if (panel > 0) {
      // Objects believed (dark dots) and the frontiers with the room type around them.
      for (int r = r0; r < r1; ++r) {
        for (int c = c0; c < c1; ++c) {
          if (!m.object.empty() && m.object[static_cast<size_t>(r) * m.cols + c] >= 0) {
            cv::circle(img, cv::Point((c - c0) * px + px / 2, (r1 - 1 - r) * px + px / 2), 2, cv::Scalar(30, 30, 30), cv::FILLED);
          }
        }
      }
      for (const auto& f : m.frontiers) {
        const cv::Point q = to_px(f.centroid.x(), f.centroid.y());
        cv::circle(img, q, 7, f.room >= 0 ? RoomColour(f.room) : cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA);
        cv::circle(img, q, 7, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
      }
    }
    std::vector<cv::Point> pts;
    for (const cv::Point2d& q : path) {
      pts.emplace_back(cvRound((q.x - m.origin.x()) / m.cell * px) - c0 * px, (r1 * px) - cvRound((q.y - m.origin.y()) / m.cell * px));
    }
    if (pts.size() > 1) cv::polylines(img, pts, false, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    if (!pts.empty()) cv::circle(img, pts.back(), 4, cv::Scalar(0, 0, 0), cv::FILLED, cv::LINE_AA);
    cv::putText(out, names[panel], {10 + panel * (w + 10), band - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  // Legend: the room types present in the truth or the map.
  for (int r = r0; r < r1; ++r) {
    for (int c = c0; c < c1; ++c) {
      const int8_t t = m.type[static_cast<size_t>(r) * m.cols + c];
      if (t >= 0) types.insert(t);
    }
  }
  int x = 10;
  for (int t : types) {
    const std::string name(api::RoomTypeName(static_cast<api::RoomType>(t)));
    cv::rectangle(out, cv::Rect(x, h + band + 8, 14, 14), RoomColour(t), cv::FILLED);
    cv::putText(out, name, {x + 18, h + band + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    x += 26 + 8 * static_cast<int>(name.size());
  }
  cv::putText(out, title + " | step " + std::to_string(step) + " | grey: seen, no type; pale: predicted; dots: objects; rings: frontiers (room around them)", {10, 14},
              cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  return out;
}

// The frames of the episode's video into `path` (see ShowOptions::video).
void WriteVideo(const std::string& path, const sim::SceneModel& scene, const std::vector<api::Pose>& poses,
                const cv::Mat& map, const std::function<cv::Point(double, double)>& px, const api::SensorSpec& sensor,
                double fps) {
  sim::RendererConfig rc;
  rc.sensor = sensor;
  rc.depth = false;
  rc.instance = false;
  const std::unique_ptr<sim::Renderer> renderer = sim::Renderer::Make(scene.mesh(), rc);
  // The first-person panel as tall as the map (at least 240 px), the frame's sides even (codecs want them so).
  const int view_h = std::max(240, map.rows);
  const int view_w = static_cast<int>(std::lround(view_h * static_cast<double>(sensor.width) / sensor.height));
  const cv::Size size((view_w + map.cols + 1) / 2 * 2, (view_h + 1) / 2 * 2);
  const std::string tmp = path + ".tmp.mp4";
  cv::VideoWriter writer(tmp, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, size);
  if (!writer.isOpened()) throw IoError(path + ": OpenCV cannot write MP4 here (its FFmpeg video writer is missing)");
  std::vector<cv::Point> path_px;
  sim::Frame o;
  for (const api::Pose& pose : poses) {
    renderer->Render(pose, &o);
    const cv::Mat rgb(o.rgb.height, o.rgb.width, CV_8UC3, o.rgb.data.data());
    cv::Mat frame(size, CV_8UC3, cv::Scalar(255, 255, 255)), view;
    cv::cvtColor(rgb, view, cv::COLOR_RGB2BGR);
    cv::resize(view, view, cv::Size(view_w, view_h), 0, 0, cv::INTER_NEAREST);
    view.copyTo(frame(cv::Rect(0, 0, view_w, view_h)));
    cv::Mat top = map.clone();
    path_px.push_back(px(pose.x, pose.y));
    cv::polylines(top, path_px, false, cv::Scalar(160, 60, 0), 2, cv::LINE_AA);
    const cv::Point tip = px(pose.x + 0.5 * std::cos(pose.yaw), pose.y + 0.5 * std::sin(pose.yaw));
    cv::circle(top, path_px.back(), 6, cv::Scalar(0, 120, 255), cv::FILLED, cv::LINE_AA);
    cv::arrowedLine(top, path_px.back(), tip, cv::Scalar(0, 120, 255), 2, cv::LINE_AA, 0, 0.4);
    top.copyTo(frame(cv::Rect(view_w, 0, top.cols, top.rows)));
    writer.write(frame);
  }
  writer.release();
  fs::rename(tmp, path);
}

}  // namespace

std::string SafeName(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return out;
}

std::vector<TrajectoryMark> SightingMarks(const std::vector<std::string>& header, const std::vector<std::string>& row) {
  std::vector<TrajectoryMark> marks;
  const std::pair<const char*, const char*> columns[] = {
      {"first_detection_step", "seen"}, {"true_detection_step", "true"}, {"believed_step", "believed"}};
  for (const auto& [column, label] : columns) {
    const auto it = std::find(header.begin(), header.end(), column);
    const size_t i = static_cast<size_t>(it - header.begin());
    if (it == header.end() || i >= row.size() || row[i].empty()) continue;
    try {
      const int step = std::stoi(row[i]);
      if (step >= 0) marks.push_back({step, label});
    } catch (const std::exception&) {
      throw FormatError(std::string("episodes.csv: ") + column + " '" + row[i] + "' is not a step");
    }
  }
  return marks;
}

namespace {
// A row's field by its column's name.
const std::string& Field(const std::vector<std::string>& header, const std::vector<std::string>& row,
                         const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw FormatError("episodes.csv: no column '" + name + "'");
  const size_t i = static_cast<size_t>(it - header.begin());
  if (i >= row.size()) throw FormatError("episodes.csv: a row shorter than its header (no '" + name + "')");
  return row[i];
}
}  // namespace

cv::Mat TrajectoryPicture(const scenes::Layout& layout, const std::vector<std::string>& header,
                          const std::vector<std::string>& row, const std::vector<cv::Point2d>& poses,
                          cv::Mat* bare_map, const std::vector<TrajectoryMark>& marks) {
  if (poses.empty()) throw Error("a trajectory picture needs at least one pose");
  auto field = [&](const char* name) -> const std::string& { return Field(header, row, name); };
  const std::string& config = field("config");
  const std::string& episode_id = field("episode_id");
  scenes::TopDownOptions td;
  cv::Mat img = scenes::DrawTopDown(layout, td);
  auto px = [&](double x, double y) {
    const cv::Point2d q = scenes::TopDownPixel(layout, td, {x, y});
    return cv::Point(cvRound(q.x), cvRound(q.y));
  };
  // The target category's objects.
  const std::string& target_name = field("target");
  const auto target = api::ObjectCategoryFromName(target_name);
  for (const scenes::ObjectInstance& o : layout.objects) {
    if (target && o.category == *target) {
      cv::circle(img, px(o.position.x(), o.position.y()), 16, cv::Scalar(200, 0, 200), 3, cv::LINE_AA);
    }
  }
  if (bare_map) *bare_map = img.clone();
  std::vector<cv::Point> path;
  for (const cv::Point2d& p : poses) path.push_back(px(p.x, p.y));
  cv::polylines(img, path, false, cv::Scalar(160, 60, 0), 2, cv::LINE_AA);
  cv::circle(img, path.front(), 7, cv::Scalar(0, 160, 0), cv::FILLED, cv::LINE_AA);
  const bool success = field("success") == "1";
  cv::circle(img, path.back(), 7, success ? cv::Scalar(0, 160, 0) : cv::Scalar(0, 0, 210), 3, cv::LINE_AA);
  // The target's sightings on the path: a diamond and its label each (labels at one point stacked).
  std::map<size_t, int> at_point;
  for (const TrajectoryMark& m : marks) {
    const size_t i = std::min(static_cast<size_t>(std::max(0, m.step)), path.size() - 1);
    const cv::Point p = path[i];
    const std::vector<cv::Point> diamond = {{p.x, p.y - 7}, {p.x + 7, p.y}, {p.x, p.y + 7}, {p.x - 7, p.y}};
    cv::fillConvexPoly(img, diamond, cv::Scalar(0, 200, 255), cv::LINE_AA);
    cv::polylines(img, diamond, true, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    const int k = at_point[i]++;
    cv::putText(img, m.label + " " + std::to_string(m.step), {p.x + 9, p.y + 4 + 14 * k}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  // Caption band on top.
  // How it ended: the stop reason ("step budget spent" without one) and the failure reason; or the error.
  const std::string& stop = field("stop_reason");
  const std::string& failure = field("failure_reason");
  std::string end = stop.empty() ? "step budget spent" : stop;
  if (IsErrorReason(failure)) {
    end = failure.rfind("error", 0) == 0 ? failure : "error: " + failure;
  } else if (!failure.empty()) {
    end += " (" + failure + ")";
  }
  char caption[512];
  try {
    std::snprintf(caption, sizeof caption, "%s | %s | find %s | d0 %.1f m | %s | SPL %.2f | %s steps, path %.1f m | %s",
                  config.c_str(), episode_id.c_str(), target_name.c_str(), std::stod(field("d0")),
                  success ? "success" : "failure", std::stod(field("spl")), field("steps").c_str(),
                  std::stod(field("path_length")), end.c_str());
  } catch (const std::exception&) {
    throw FormatError("episodes.csv row " + config + " / " + episode_id + ": d0, spl or path_length is not a number");
  }
  int base = 0;
  const double scale = 0.5;
  const cv::Size ts = cv::getTextSize(caption, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
  cv::Mat out(img.rows + ts.height + 16, std::max(img.cols, ts.width + 16), CV_8UC3, cv::Scalar(255, 255, 255));
  img.copyTo(out(cv::Rect(0, ts.height + 16, img.cols, img.rows)));
  cv::putText(out, caption, {8, ts.height + 6}, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  return out;
}

namespace {
// A row's configuration as the suite in run.json gives it (policy,
// parameters, detector, oracles), for a replay.
EpisodeSettings ReplaySettings(const nlohmann::json& suite, const std::string& config, const std::string& policy) {
  EpisodeSettings s;
  s.policy = policy;
  s.detector = DetectorFromJson(suite.at("detector"));
  for (const auto& c : suite.at("configs")) {
    if (c.at("name") != config) continue;
    for (const auto& [k, v] : c.at("params").items()) {
      s.params[k] = v.is_string() ? agent::ParamValue(v.get<std::string>()) : agent::ParamValue(v.get<double>());
    }
    if (c.contains("detector")) s.detector = DetectorFromJson(c.at("detector"));
    if (c.contains("privileged")) s.oracles = c.at("privileged").get<std::vector<std::string>>();
  }
  return s;
}

// The episode a row ran, from the suite's episodes file; an error when it is not there.
std::optional<sim::Episode> FindEpisode(const nlohmann::json& suite, const std::string& dataset, const std::string& cache,
                                        const std::string& episode_id) {
  const std::string episodes_path = (fs::path(scenes::DatasetFolder(dataset, cache)) / suite.at("episodes").get<std::string>()).string();
  std::optional<sim::Episode> episode;
  // A suite with seeds names its rows "<id>@s<seed>".
  const bool seeded = suite.contains("seeds") && suite.at("seeds").is_array() && !suite.at("seeds").empty();
  const std::string file_id = seeded ? SplitSeededEpisodeId(episode_id).first : episode_id;
  for (const sim::Episode& e : sim::ReadEpisodes(episodes_path)) {
    if (e.id == file_id) episode = e;
  }
  if (!episode) throw Error(episodes_path + ": no episode " + episode_id);
  return episode;
}
}  // namespace

std::string ShowEpisode(const std::string& results_dir, const std::string& episode_id, const ShowOptions& options,
                        std::string* eam_png, std::string* video_path) {
  const fs::path dir(results_dir);
  const std::string run_path = (dir / "run.json").string();
  if (!fs::exists(run_path)) throw Error(results_dir + ": no run.json (not a results folder of zsonbench run)");
  const nlohmann::json run = nlohmann::json::parse(scenes::ReadFile(run_path));
  const std::string dataset = run.at("suite").at("dataset").get<std::string>();

  // The row(s) of this episode, by column name.
  const CsvTable episodes = ReadCsvTable((dir / "episodes.csv").string());
  const std::vector<std::string>& header = episodes.header;
  const int config_col = episodes.Need("config"), id_col = episodes.Need("episode_id");
  std::vector<std::vector<std::string>> rows;
  std::set<std::string> configs;
  for (const std::vector<std::string>& f : episodes.rows) {
    if (f[id_col] != episode_id) continue;
    configs.insert(f[config_col]);
    if (options.config.empty() || f[config_col] == options.config) rows.push_back(f);
  }
  if (configs.empty()) throw Error(results_dir + ": no row for episode '" + episode_id + "' in episodes.csv");
  if (rows.empty()) throw Error(results_dir + ": episode '" + episode_id + "' has no row for configuration '" + options.config + "'");
  if (rows.size() > 1) {
    std::string names;
    for (const auto& c : configs) names += (names.empty() ? "" : ", ") + c;
    throw Error(results_dir + ": episode '" + episode_id + "' ran in several configurations (" + names +
                "): choose one with --config");
  }
  const std::vector<std::string>& row = rows.front();
  auto field = [&](const char* name) -> const std::string& { return row[episodes.Need(name)]; };
  const std::string config = field("config");

  // Its trajectory.
  std::vector<cv::Point2d> poses;
  std::vector<api::Pose> full;  // with the heading, for the video
  {
    std::istringstream in(scenes::ReadFile((dir / "trajectories.jsonl").string()));
    for (std::string line; std::getline(in, line);) {
      if (line.find(episode_id) == std::string::npos) continue;
      const nlohmann::json j = nlohmann::json::parse(line);
      if (j.at("config") != config || j.at("episode_id") != episode_id) continue;
      for (const auto& p : j.at("poses")) {
        poses.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
        full.push_back({p.at(0).get<double>(), p.at(1).get<double>(), p.size() > 2 ? p.at(2).get<double>() : 0.0});
      }
    }
  }
  if (poses.empty()) throw Error(results_dir + ": no trajectory for " + config + " / " + episode_id + " in trajectories.jsonl");

  const std::string cache = options.cache_dir.empty() ? scenes::DefaultCacheDir() : options.cache_dir;
  const std::string scene_path = (fs::path(scenes::DatasetFolder(dataset, cache)) / field("scene")).string();
  if (!fs::exists(scene_path)) {
    throw Error(scene_path + " does not exist: the scene of " + episode_id + " (make it with zsonbench scenes build " +
                dataset + ")");
  }
  const auto scene = sim::SceneModel::Load(scene_path);
  cv::Mat bare_map;  // the video draws the path step by step
  const cv::Mat out = TrajectoryPicture(scene->layout(), header, row, poses, &bare_map, SightingMarks(header, row));
  const scenes::Layout& layout = scene->layout();
  const scenes::TopDownOptions td;
  auto px = [&](double x, double y) {
    const cv::Point2d q = scenes::TopDownPixel(layout, td, {x, y});
    return cv::Point(cvRound(q.x), cvRound(q.y));
  };

  const std::string png = options.out.empty()
                              ? (dir / "show" / (SafeName(config) + "__" + SafeName(episode_id) + ".png")).string()
                              : options.out;
  if (fs::path(png).has_parent_path()) fs::create_directories(fs::path(png).parent_path());
  std::vector<uint8_t> bytes;
  if (!cv::imencode(".png", out, bytes)) throw IoError(png + ": PNG encoding failed");
  scenes::WriteFileAtomic(png, std::string(bytes.begin(), bytes.end()));

  if (options.video) {
    const std::string mp4 = png.substr(0, png.size() - 4) + ".mp4";
    WriteVideo(mp4, *scene, full, bare_map, px, sim::EnvConfig().sensor, options.fps);
    if (video_path) *video_path = mp4;
  }

  if (options.eam_step >= 0) {
    // Replay the row: the same policy, parameters, seed and sensor noise give the same steps.
    const nlohmann::json& suite = run.at("suite");
    EpisodeSettings s = ReplaySettings(suite, config, field("policy"));
    s.seed = std::stoull(field("seed"));
    s.max_steps = std::stoi(field("max_steps"));
    s.success_distance = std::stod(field("success_distance"));
    const std::optional<sim::Episode> episode = FindEpisode(suite, dataset, cache, episode_id);
    agent::RoomTypeMap map;
    int at = -1;
    s.observer = [&](int step, const agent::Policy& policy) {
      if (step <= options.eam_step && policy.room_map(&map)) at = step;
    };
    const EpisodeResult r = RunEpisode(scene, *episode, s);
    if (!r.failure.empty()) throw Error("show --eam: the replay failed: " + r.failure);
    if (at < 0) throw Error("show --eam: policy " + s.policy + " keeps no room map (an EAM policy does: eam-frontier)");
    std::vector<cv::Point2d> so_far;
    for (int k = 0; k <= at && k < static_cast<int>(r.trajectory.size()); ++k) so_far.emplace_back(r.trajectory[k].x, r.trajectory[k].y);
    const cv::Mat pic = DrawRoomMaps(map, scene->nav(), so_far, at, config + " | " + episode_id);
    const std::string epng = png.substr(0, png.size() - 4) + "__eam" + std::to_string(at) + ".png";
    std::vector<uint8_t> eb;
    if (!cv::imencode(".png", pic, eb)) throw IoError(epng + ": PNG encoding failed");
    scenes::WriteFileAtomic(epng, std::string(eb.begin(), eb.end()));
    if (eam_png) *eam_png = epng;
  }
  return png;
}

}  // namespace zsn::bench
