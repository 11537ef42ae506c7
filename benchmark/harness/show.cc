#include "benchmark/harness/show.h"

#include <filesystem>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "benchmark/harness/results.h"
#include "scenes/dataset/recipe.h"
#include "scenes/layout/file_io.h"
#include "scenes/topdown/topdown.h"
#include "sim/api/error.h"
#include "sim/env/scene_model.h"

namespace zsn::bench {
namespace {

namespace fs = std::filesystem;

std::string SafeName(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return out;
}

}  // namespace

std::string ShowEpisode(const std::string& results_dir, const std::string& episode_id, const ShowOptions& options) {
  const fs::path dir(results_dir);
  const std::string run_path = (dir / "run.json").string();
  if (!fs::exists(run_path)) throw Error(results_dir + ": no run.json (not a results folder of zsonbench run)");
  const nlohmann::json run = nlohmann::json::parse(scenes::ReadFile(run_path));
  const std::string dataset = run.at("suite").at("dataset").get<std::string>();

  // The row(s) of this episode.
  std::istringstream csv(scenes::ReadFile((dir / "episodes.csv").string()));
  std::string line;
  std::getline(csv, line);
  std::vector<std::vector<std::string>> rows;
  std::set<std::string> configs;
  while (std::getline(csv, line)) {
    std::vector<std::string> f = SplitCsvLine(line);
    if (f.size() < 20 || f[3] != episode_id) continue;
    configs.insert(f[0]);
    if (options.config.empty() || f[0] == options.config) rows.push_back(std::move(f));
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
  const std::string config = row[0];

  // Its trajectory.
  std::vector<cv::Point2d> poses;
  {
    std::istringstream in(scenes::ReadFile((dir / "trajectories.jsonl").string()));
    while (std::getline(in, line)) {
      if (line.find(episode_id) == std::string::npos) continue;
      const nlohmann::json j = nlohmann::json::parse(line);
      if (j.at("config") != config || j.at("episode_id") != episode_id) continue;
      for (const auto& p : j.at("poses")) poses.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
    }
  }
  if (poses.empty()) throw Error(results_dir + ": no trajectory for " + config + " / " + episode_id + " in trajectories.jsonl");

  const std::string cache = options.cache_dir.empty() ? scenes::DefaultCacheDir() : options.cache_dir;
  const std::string scene_path = (fs::path(scenes::DatasetFolder(dataset, cache)) / row[4]).string();
  if (!fs::exists(scene_path)) {
    throw Error(scene_path + " does not exist: the scene of " + episode_id + " (make it with zsonbench scenes build " +
                dataset + ")");
  }
  const auto scene = sim::SceneModel::Load(scene_path);
  const scenes::Layout& layout = scene->layout();
  scenes::TopDownOptions td;
  cv::Mat img = scenes::DrawTopDown(layout, td);
  auto px = [&](double x, double y) {
    const cv::Point2d q = scenes::TopDownPixel(layout, td, {x, y});
    return cv::Point(cvRound(q.x), cvRound(q.y));
  };
  // The target category's objects.
  const auto target = api::ObjectCategoryFromName(row[5]);
  for (const scenes::ObjectInstance& o : layout.objects) {
    if (target && o.category == *target) {
      cv::circle(img, px(o.position.x(), o.position.y()), 16, cv::Scalar(200, 0, 200), 3, cv::LINE_AA);
    }
  }
  std::vector<cv::Point> path;
  for (const cv::Point2d& p : poses) path.push_back(px(p.x, p.y));
  cv::polylines(img, path, false, cv::Scalar(160, 60, 0), 2, cv::LINE_AA);
  cv::circle(img, path.front(), 7, cv::Scalar(0, 160, 0), cv::FILLED, cv::LINE_AA);
  const bool success = row[12] == "1";
  cv::circle(img, path.back(), 7, success ? cv::Scalar(0, 160, 0) : cv::Scalar(0, 0, 210), 3, cv::LINE_AA);
  // Caption band on top.
  char caption[512];
  std::snprintf(caption, sizeof caption, "%s | %s | find %s | d0 %.1f m | %s | SPL %.2f | %s steps, path %.1f m | %s",
                config.c_str(), episode_id.c_str(), row[5].c_str(), std::stod(row[9]), success ? "success" : "failure",
                std::stod(row[13]), row[10].c_str(), std::stod(row[16]),
                !row[19].empty() ? ("error: " + row[19]).c_str() : (row[18].empty() ? "step budget spent" : row[18].c_str()));
  int base = 0;
  const double scale = 0.5;
  const cv::Size ts = cv::getTextSize(caption, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
  cv::Mat out(img.rows + ts.height + 16, std::max(img.cols, ts.width + 16), CV_8UC3, cv::Scalar(255, 255, 255));
  img.copyTo(out(cv::Rect(0, ts.height + 16, img.cols, img.rows)));
  cv::putText(out, caption, {8, ts.height + 6}, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);

  const std::string png = options.out.empty()
                              ? (dir / "show" / (SafeName(config) + "__" + SafeName(episode_id) + ".png")).string()
                              : options.out;
  if (fs::path(png).has_parent_path()) fs::create_directories(fs::path(png).parent_path());
  std::vector<uint8_t> bytes;
  if (!cv::imencode(".png", out, bytes)) throw IoError(png + ": PNG encoding failed");
  scenes::WriteFileAtomic(png, std::string(bytes.begin(), bytes.end()));
  return png;
}

}  // namespace zsn::bench
