#include "agent/sbert/classifier.h"

#include "core/shipped.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numeric>
#include <set>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file_io.h"

namespace zsn::agent::sbert {
namespace {

const std::vector<api::RoomType>& Types() {
  static const std::vector<api::RoomType> t = api::AllRoomTypes();
  return t;
}

size_t IndexOf(api::RoomType r) {
  const auto& t = Types();
  return static_cast<size_t>(std::find(t.begin(), t.end(), r) - t.begin());
}

std::vector<double> Uniform() { return std::vector<double>(Types().size(), 1.0 / Types().size()); }

std::vector<double> Softmax(const std::vector<double>& logits) {
  const double top = *std::max_element(logits.begin(), logits.end());
  std::vector<double> p(logits.size());
  double z = 0.0;
  for (size_t i = 0; i < p.size(); ++i) z += (p[i] = std::exp(logits[i] - top));
  for (double& v : p) v /= z;
  return p;
}

bool NoObjects(const std::vector<std::string>& objects) {
  return std::all_of(objects.begin(), objects.end(), [](const std::string& o) { return o.empty(); });
}

}  // namespace

EmbeddingClassifier::EmbeddingClassifier(std::shared_ptr<const SentenceEncoder> encoder, double temperature,
                                         std::string name)
    : encoder_(std::move(encoder)), temperature_(temperature), name_(std::move(name)) {
  if (!encoder_) throw Error("EmbeddingClassifier: no encoder");
  if (!(temperature_ > 0.0)) throw Error("EmbeddingClassifier: the temperature must be positive");
  std::vector<std::string> names;
  for (api::RoomType r : Types()) names.emplace_back(api::RoomTypeText(r));
  rooms_ = encoder_->EmbedBatch(names);
}

std::vector<double> EmbeddingClassifier::Similarities(const std::vector<std::string>& objects) const {
  const std::vector<float> e = encoder_->Embed(Describe(objects));
  std::vector<double> s;
  for (const auto& r : rooms_) s.push_back(Dot(e, r));
  return s;
}

std::vector<double> EmbeddingClassifier::Classify(const std::vector<std::string>& objects) const {
  if (NoObjects(objects)) return Uniform();
  std::vector<double> s = Similarities(objects);
  for (double& v : s) v /= temperature_;
  return Softmax(s);
}

std::vector<std::vector<double>> EmbeddingClassifier::ClassifyBatch(
    const std::vector<std::vector<std::string>>& lists) const {
  std::vector<std::string> texts;
  for (const auto& l : lists) texts.push_back(Describe(l));
  const std::vector<std::vector<float>> e = encoder_->EmbedBatch(texts);
  std::vector<std::vector<double>> out;
  for (size_t i = 0; i < lists.size(); ++i) {
    if (NoObjects(lists[i])) {
      out.push_back(Uniform());
      continue;
    }
    std::vector<double> s;
    for (const auto& r : rooms_) s.push_back(Dot(e[i], r) / temperature_);
    out.push_back(Softmax(s));
  }
  return out;
}

double EmbeddingClassifier::FitTemperature(const std::vector<RoomSample>& samples) {
  std::vector<std::pair<std::vector<double>, size_t>> sims;
  std::vector<std::string> texts;
  std::vector<size_t> truth;
  for (const RoomSample& s : samples) {
    if (NoObjects(s.objects)) continue;
    texts.push_back(Describe(s.objects));
    truth.push_back(IndexOf(s.room));
  }
  for (size_t begin = 0; begin < texts.size(); begin += 256) {
    const std::vector<std::string> chunk(texts.begin() + begin, texts.begin() + std::min(texts.size(), begin + 256));
    const auto e = encoder_->EmbedBatch(chunk);
    for (size_t i = 0; i < e.size(); ++i) {
      std::vector<double> s;
      for (const auto& r : rooms_) s.push_back(Dot(e[i], r));
      sims.push_back({s, truth[begin + i]});
    }
  }
  if (sims.empty()) return temperature_;
  double best = temperature_, best_nll = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 60; ++k) {
    const double t = 0.005 * std::pow(400.0, k / 60.0);  // 0.005 .. 2
    double nll = 0.0;
    for (const auto& [s, truth] : sims) {
      std::vector<double> l = s;
      for (double& v : l) v /= t;
      nll -= std::log(std::max(Softmax(l)[truth], 1e-300));
    }
    if (nll < best_nll) {
      best_nll = nll;
      best = t;
    }
  }
  temperature_ = best;
  return best;
}

NaiveBayesClassifier::NaiveBayesClassifier(const std::vector<RoomSample>& train, double alpha)
    : log_prior_(Types().size()), rooms_per_class_(Types().size(), 0), alpha_(alpha) {
  if (train.empty()) throw Error("NaiveBayesClassifier: no training rooms");
  for (const RoomSample& s : train) {
    const size_t c = IndexOf(s.room);
    ++rooms_per_class_[c];
    for (const std::string& o : std::set<std::string>(s.objects.begin(), s.objects.end())) {
      auto& v = present_[o];
      if (v.empty()) v.assign(Types().size(), 0);
      ++v[c];
    }
  }
  SetPriors(train.size());
}

double EmbeddingClassifier::SavedTemperature(const std::string& dir) {
  const std::string path = dir + "/classifier.json";
  if (!std::filesystem::exists(path)) return 0.05;
  try {
    return nlohmann::json::parse(api::ReadFile(path)).value("temperature", 0.05);
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(path + ": " + e.what());
  }
}

void NaiveBayesClassifier::SetPriors(size_t rooms) {
  log_prior_.assign(Types().size(), 0.0);
  for (size_t c = 0; c < Types().size(); ++c) {
    log_prior_[c] = std::log((rooms_per_class_[c] + alpha_) / (rooms + alpha_ * Types().size()));
  }
}

void NaiveBayesClassifier::Save(const std::string& path) const {
  nlohmann::ordered_json j;
  j["classifier"] = "naive-bayes";
  j["alpha"] = alpha_;
  nlohmann::ordered_json classes = nlohmann::ordered_json::array();
  for (api::RoomType t : Types()) classes.push_back(std::string(api::RoomTypeName(t)));
  j["classes"] = classes;
  j["rooms_per_class"] = rooms_per_class_;
  nlohmann::ordered_json present = nlohmann::ordered_json::object();
  for (const auto& [object, counts] : present_) present[object] = counts;
  j["present"] = present;
  api::WriteFileAtomic(path, j.dump(1) + "\n");
}

NaiveBayesClassifier NaiveBayesClassifier::Load(const std::string& asked) {
  const std::string path = api::ShippedPath(asked);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(api::ReadFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(path + ": not JSON: " + e.what());
  }
  NaiveBayesClassifier c{Empty{}};
  try {
    c.alpha_ = j.at("alpha").get<double>();
    const auto classes = j.at("classes").get<std::vector<std::string>>();
    if (classes.size() != Types().size()) throw FormatError(path + ": \"classes\" must list the " + std::to_string(Types().size()) + " room types");
    for (size_t i = 0; i < classes.size(); ++i) {
      if (classes[i] != api::RoomTypeName(Types()[i])) throw FormatError(path + ": \"classes\"[" + std::to_string(i) + "] is " + classes[i] + ", expected " + std::string(api::RoomTypeName(Types()[i])));
    }
    c.rooms_per_class_ = j.at("rooms_per_class").get<std::vector<int>>();
    if (c.rooms_per_class_.size() != Types().size()) throw FormatError(path + ": \"rooms_per_class\" has the wrong length");
    for (const auto& [object, counts] : j.at("present").items()) {
      c.present_[object] = counts.get<std::vector<int>>();
      if (c.present_[object].size() != Types().size()) throw FormatError(path + ": \"present\"." + object + " has the wrong length");
    }
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(path + ": " + e.what());
  }
  size_t rooms = 0;
  for (int n : c.rooms_per_class_) rooms += static_cast<size_t>(n);
  if (rooms == 0) throw FormatError(path + ": no training rooms");
  c.SetPriors(rooms);
  return c;
}

std::vector<double> NaiveBayesClassifier::Classify(const std::vector<std::string>& objects) const {
  if (NoObjects(objects)) return Uniform();
  std::vector<double> l = log_prior_;
  // Bernoulli over the objects seen (absent objects are not evidence: a frame shows a part of a room).
  for (const std::string& o : std::set<std::string>(objects.begin(), objects.end())) {
    auto it = present_.find(o);
    if (it == present_.end()) continue;  // never seen in training: no evidence
    for (size_t c = 0; c < l.size(); ++c) {
      l[c] += std::log((it->second[c] + alpha_) / (rooms_per_class_[c] + 2.0 * alpha_));
    }
  }
  return Softmax(l);
}

MajorityClassifier::MajorityClassifier(const std::vector<RoomSample>& train) : prior_(Types().size(), 0.0) {
  if (train.empty()) throw Error("MajorityClassifier: no training rooms");
  for (const RoomSample& s : train) prior_[IndexOf(s.room)] += 1.0 / train.size();
}

std::vector<double> MajorityClassifier::Classify(const std::vector<std::string>& objects) const {
  return NoObjects(objects) ? Uniform() : prior_;
}

EvalReport Evaluate(const SceneClassifier& classifier, const std::vector<RoomSample>& samples) {
  const size_t k = Types().size();
  EvalReport r;
  r.support.assign(k, 0);
  r.correct.assign(k, 0);
  r.predicted.assign(k, 0);
  r.confusion.assign(k, std::vector<int>(k, 0));
  int top1 = 0, top3 = 0;
  // Embedding classifiers answer in batches of 256.
  std::vector<std::vector<double>> batched;
  if (const auto* e = dynamic_cast<const EmbeddingClassifier*>(&classifier)) {
    for (size_t begin = 0; begin < samples.size(); begin += 256) {
      std::vector<std::vector<std::string>> lists;
      for (size_t i = begin; i < std::min(samples.size(), begin + 256); ++i) lists.push_back(samples[i].objects);
      for (auto& p : e->ClassifyBatch(lists)) batched.push_back(std::move(p));
    }
  }
  for (size_t i = 0; i < samples.size(); ++i) {
    const RoomSample& s = samples[i];
    const std::vector<double> p = batched.empty() ? classifier.Classify(s.objects) : batched[i];
    std::vector<size_t> order(k);
    std::iota(order.begin(), order.end(), 0);
    // Highest first; ties to the lower index, so the answer is deterministic.
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return p[a] > p[b]; });
    const size_t truth = IndexOf(s.room);
    ++r.support[truth];
    ++r.predicted[order[0]];
    ++r.confusion[truth][order[0]];
    if (order[0] == truth) {
      ++top1;
      ++r.correct[truth];
    }
    if (std::find(order.begin(), order.begin() + 3, truth) != order.begin() + 3) ++top3;
  }
  r.n = static_cast<int>(samples.size());
  if (r.n > 0) {
    r.top1 = static_cast<double>(top1) / r.n;
    r.top3 = static_cast<double>(top3) / r.n;
  }
  return r;
}

}  // namespace zsn::agent::sbert
