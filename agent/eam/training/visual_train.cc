#include "agent/eam/training/visual_train.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numeric>

#include "agent/eam/visual_net.h"
#include "core/error.h"
#include "core/rng.h"
#include "sim/env/env.h"
#include "sim/env/scene_model.h"

namespace zsn::agent::eam {
namespace fs = std::filesystem;

void HoldOutHouses(std::vector<VisualSample>& samples, int held_out, std::vector<VisualSample>* held) {
  if (held_out < 0) throw Error("HoldOutHouses: a negative number of houses");
  std::vector<std::string> houses;
  for (const VisualSample& s : samples) houses.push_back(s.house);
  std::sort(houses.begin(), houses.end());
  houses.erase(std::unique(houses.begin(), houses.end()), houses.end());
  if (held_out == 0) return;
  if (held_out >= static_cast<int>(houses.size())) {
    throw Error("HoldOutHouses: holding out " + std::to_string(held_out) + " of " + std::to_string(houses.size()) +
                " houses leaves none to train on");
  }
  const std::string& first_held = houses[houses.size() - static_cast<size_t>(held_out)];
  std::vector<VisualSample> kept;
  for (VisualSample& s : samples) (s.house >= first_held ? *held : kept).push_back(std::move(s));
  samples = std::move(kept);
}

std::vector<VisualSample> RenderRoomFrames(const std::string& folder, int houses, const VisualFrameOptions& o,
                                           const Log& log) {
  std::vector<std::string> scenes;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 11 && name.substr(name.size() - 11) == ".scene.json") scenes.push_back(entry.path().string());
  }
  std::sort(scenes.begin(), scenes.end());
  if (scenes.empty()) throw Error(folder + ": no *.scene.json (build the data set with zsonbench scenes build)");
  if (houses > 0 && static_cast<int>(scenes.size()) > houses) scenes.resize(houses);
  std::vector<VisualSample> out;
  for (size_t h = 0; h < scenes.size(); ++h) {
    const std::shared_ptr<const sim::SceneModel> scene = sim::SceneModel::Load(scenes[h]);
    const sim::NavGrid& nav = scene->nav();
    std::vector<cv::Point> cells;
    cv::findNonZero(nav.navigable(), cells);
    if (cells.empty()) continue;
    sim::EnvConfig ec;
    ec.detect = false;
    sim::Env env(scene, ec);
    Rng rng(o.seed * 1000003ULL + h);
    int made = 0, skipped = 0;
    for (int attempt = 0; attempt < 4 * o.frames_per_house && made < o.frames_per_house; ++attempt) {
      const cv::Point c = cells[static_cast<size_t>(rng.Int(0, static_cast<int>(cells.size()) - 1))];
      const scenes::Vec2 p = nav.spec().Center(c.x, c.y);
      sim::Episode e;
      e.id = "frame";
      e.start = api::Pose{p.x(), p.y(), rng.Uniform(-M_PI, M_PI)};
      const api::Observation obs = env.Reset(e);
      // The room under most of the visible floor.
      std::map<int, int> votes;
      int floor = 0;
      for (int row = 0; row < obs.depth.height; row += 2) {
        for (int col = 0; col < obs.depth.width; col += 2) {
          const double z = obs.depth.at(row, col);
          if (z <= ec.sensor.min_depth + 1e-3 || z >= ec.sensor.max_depth - 1e-3) continue;
          const Eigen::Vector3d q = api::BackProject(obs.pose, ec.sensor, row, col, z);
          if (std::abs(q.z()) > 0.05) continue;
          const cv::Point g = nav.spec().ToCell(scenes::Vec2(q.x(), q.y()));
          if (!nav.spec().InBounds(g)) continue;
          const int room = nav.room_type().at<int32_t>(g);
          if (room < 0) continue;
          ++votes[room];
          ++floor;
        }
      }
      int best = -1, count = 0;
      for (const auto& [room, n] : votes) {
        if (n > count) best = room, count = n;
      }
      if (floor < o.min_floor_points || count < o.min_share * floor) {
        ++skipped;
        continue;
      }
      out.push_back({VisualRoomClassifier::Prepare(obs.rgb, o.net), best, fs::path(scenes[h]).filename().string()});
      ++made;
    }
    if (log && (h + 1) % 10 == 0) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s: %zu of %zu houses, %zu frames", folder.c_str(), h + 1, scenes.size(), out.size());
      log(buf);
    }
  }
  return out;
}

namespace {

torch::Tensor Batch(const std::vector<VisualSample>& s, const std::vector<size_t>& idx, size_t from, size_t to,
                    const VisualRoomConfig& c, torch::Tensor* labels) {
  const int64_t n = static_cast<int64_t>(to - from);
  torch::Tensor x = torch::empty({n, 3, c.height, c.width}, torch::kFloat);
  torch::Tensor y = torch::empty({n}, torch::kLong);
  float* xp = x.data_ptr<float>();
  int64_t* yp = y.data_ptr<int64_t>();
  const size_t per = static_cast<size_t>(3) * c.height * c.width;
  for (size_t k = from; k < to; ++k) {
    std::copy(s[idx[k]].input.begin(), s[idx[k]].input.end(), xp + (k - from) * per);
    yp[k - from] = s[idx[k]].room;
  }
  *labels = y;
  return x;
}

}  // namespace

double VisualTop1(const VisualRoomClassifier& model, const std::vector<VisualSample>& samples,
                  std::vector<std::vector<int>>* confusion) {
  if (samples.empty()) return 0.0;
  const VisualRoomConfig& c = model.config();
  torch::NoGradGuard no_grad;
  model.impl().net->eval();
  std::vector<size_t> idx(samples.size());
  std::iota(idx.begin(), idx.end(), 0);
  if (confusion) confusion->assign(api::kNumRoomTypes, std::vector<int>(api::kNumRoomTypes, 0));
  int right = 0;
  for (size_t from = 0; from < samples.size(); from += 128) {
    const size_t to = std::min(samples.size(), from + 128);
    torch::Tensor y;
    const torch::Tensor x = Batch(samples, idx, from, to, c, &y);
    const torch::Tensor pred = model.impl().net->forward(x).argmax(1);
    for (int64_t k = 0; k < pred.size(0); ++k) {
      const int64_t p = pred[k].item<int64_t>(), t = y[k].item<int64_t>();
      right += p == t;
      if (confusion) ++(*confusion)[t][p];
    }
  }
  return static_cast<double>(right) / samples.size();
}

std::shared_ptr<VisualRoomClassifier> TrainVisualRoom(const std::vector<VisualSample>& train,
                                                      const std::vector<VisualSample>& val, const VisualRoomConfig& c,
                                                      const VisualTrainOptions& o, const Log& log,
                                                      VisualTrainReport* report) {
  if (train.empty()) throw Error("train visual-room: no training frames");
  std::shared_ptr<VisualRoomClassifier> model = VisualRoomClassifier::Create(c, o.seed);
  std::shared_ptr<VisualRoomClassifier> best = VisualRoomClassifier::Create(c, o.seed);
  VisualNet& net = model->impl().net;
  torch::optim::AdamW opt(net->parameters(), torch::optim::AdamWOptions(o.lr).weight_decay(o.weight_decay));
  Rng rng(o.seed ^ 0x9e3779b97f4a7c15ULL);
  std::vector<size_t> idx(train.size());
  std::iota(idx.begin(), idx.end(), 0);
  // Class weights against the imbalance (bedrooms and living rooms dominate).
  std::vector<double> count(api::kNumRoomTypes, 0.0);
  for (const VisualSample& s : train) count[s.room] += 1.0;
  std::vector<float> weight(api::kNumRoomTypes, 0.0f);
  for (int k = 0; k < api::kNumRoomTypes; ++k) {
    weight[k] = count[k] > 0 ? static_cast<float>(std::sqrt(train.size() / (api::kNumRoomTypes * count[k]))) : 0.0f;
  }
  const torch::Tensor class_weight = torch::from_blob(weight.data(), {api::kNumRoomTypes}, torch::kFloat).clone();
  double best_val = -1.0;
  VisualTrainReport r;
  for (int epoch = 1; epoch <= o.epochs; ++epoch) {
    for (size_t i = idx.size(); i > 1; --i) std::swap(idx[i - 1], idx[static_cast<size_t>(rng.Int(0, static_cast<int>(i) - 1))]);
    net->train();
    double loss_sum = 0.0;
    int batches = 0;
    // Cosine learning-rate decay over the epochs.
    const double lr = o.lr * 0.5 * (1.0 + std::cos(M_PI * (epoch - 1) / std::max(1, o.epochs)));
    for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamWOptions&>(g.options()).lr(lr);
    for (size_t from = 0; from < idx.size(); from += static_cast<size_t>(o.batch)) {
      const size_t to = std::min(idx.size(), from + static_cast<size_t>(o.batch));
      torch::Tensor y;
      torch::Tensor x = Batch(train, idx, from, to, c, &y);
      if (rng.Bernoulli(0.5)) x = x.flip({3});  // a mirrored room is the same room
      const torch::Tensor loss = torch::nn::functional::cross_entropy(
          net->forward(x), y, torch::nn::functional::CrossEntropyFuncOptions().weight(class_weight));
      opt.zero_grad();
      loss.backward();
      opt.step();
      loss_sum += loss.item<double>();
      ++batches;
    }
    const double tr = VisualTop1(*model, train), va = val.empty() ? tr : VisualTop1(*model, val);
    if (log) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "epoch %d: lr %.5f loss %.4f train top-1 %.1f%% held-out top-1 %.1f%%", epoch, lr,
                    loss_sum / std::max(1, batches), 100.0 * tr, 100.0 * va);
      log(buf);
    }
    if (va > best_val) {
      best_val = va;
      r.best_epoch = epoch;
      r.train_top1 = tr;
      r.val_top1 = va;
      torch::NoGradGuard no_grad;
      auto dst = best->impl().net->parameters();
      auto src = net->parameters();
      for (size_t k = 0; k < dst.size(); ++k) dst[k].copy_(src[k]);
    }
  }
  best->impl().net->eval();
  if (report) *report = r;
  return best;
}

}  // namespace zsn::agent::eam
