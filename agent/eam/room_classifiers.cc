#include "agent/eam/room_classifiers.h"

#include <map>
#include <mutex>

#include "agent/reasoning/embedded.h"
#include "agent/sbert/rooms.h"
#include "sim/api/error.h"

namespace zsn::agent::eam {
namespace {

// LLM-EAM: the Reasoner's classification question (kClassify) as a scene
// classifier. The reasoner is shared by the workers: one question at a time.
class ReasonerRoomClassifier final : public sbert::SceneClassifier {
 public:
  explicit ReasonerRoomClassifier(std::unique_ptr<reasoning::Reasoner> reasoner) : reasoner_(std::move(reasoner)) {}
  std::vector<double> Classify(const std::vector<std::string>& objects) const override {
    reasoning::Request q;
    q.question = reasoning::Question::kClassify;
    for (const std::string& o : objects) {
      if (const auto k = api::ObjectCategoryFromName(api::NormalizeLabel(o))) q.objects.push_back(*k);
    }
    q.candidates = reasoning::RoomCandidates();
    std::vector<double> p(api::kNumRoomTypes, 0.0);
    reasoning::Reply a;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      a = reasoner_->Ask(q);
    }
    double sum = 0.0;
    for (const reasoning::Ranked& x : a.ranked) {
      if (x.id >= 0 && x.id < api::kNumRoomTypes) p[x.id] = x.score, sum += x.score;
    }
    if (a.failed || sum <= 0.0) return std::vector<double>(api::kNumRoomTypes, 1.0 / api::kNumRoomTypes);
    for (double& x : p) x /= sum;
    return p;
  }
  std::string name() const override { return "reasoner"; }

 private:
  mutable std::mutex mutex_;
  std::unique_ptr<reasoning::Reasoner> reasoner_;
};

// An encoder's answers kept for the whole process (the workers share it): a
// scene description is classified once, however many episodes see it. The
// encoder is deterministic, so the rows are those without the memo. At most
// kMaxEntries descriptions are kept; beyond that new ones are computed each
// time.
class MemoClassifier final : public sbert::SceneClassifier {
 public:
  static constexpr size_t kMaxEntries = 1 << 16;
  explicit MemoClassifier(std::shared_ptr<const sbert::SceneClassifier> inner) : inner_(std::move(inner)) {}
  std::vector<double> Classify(const std::vector<std::string>& objects) const override {
    const std::string key = sbert::Describe(objects);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (auto it = memo_.find(key); it != memo_.end()) return it->second;
    }
    std::vector<double> p = inner_->Classify(objects);
    std::lock_guard<std::mutex> lock(mutex_);
    if (memo_.size() < kMaxEntries) memo_.emplace(key, p);
    return p;
  }
  std::string name() const override { return inner_->name(); }

 private:
  std::shared_ptr<const sbert::SceneClassifier> inner_;
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::vector<double>> memo_;
};

}  // namespace

const std::vector<std::string>& RoomClassifierNames() {
  static const std::vector<std::string> names = {"sbert", "sbert-base", "naive-bayes", "reasoner", "visual"};
  return names;
}

std::shared_ptr<const sbert::SceneClassifier> LoadEmbeddingClassifier(const std::string& dir, const std::string& name) {
  std::shared_ptr<const sbert::SentenceEncoder> encoder = sbert::SentenceEncoder::Load(dir);
  return std::make_shared<sbert::EmbeddingClassifier>(encoder, sbert::EmbeddingClassifier::SavedTemperature(dir), name);
}

RoomClassifier LoadRoomClassifier(const std::string& name, const ClassifierPaths& paths) {
  static std::mutex mutex;
  static std::map<std::string, RoomClassifier> loaded;
  std::string known;
  for (const std::string& n : RoomClassifierNames()) known += (known.empty() ? "" : ", ") + n;
  std::string key, source;
  if (name == "sbert") {
    source = paths.sbert;
  } else if (name == "sbert-base") {
    source = paths.sbert_base;
  } else if (name == "naive-bayes") {
    source = paths.naive_bayes;
  } else if (name == "reasoner") {
    source = paths.commonsense;
  } else if (name == "visual") {
    source = paths.visual;
  } else {
    throw Error("unknown room classifier \"" + name + "\" (known: " + known + ")");
  }
  key = name + "|" + source;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = loaded.find(key);
  if (it != loaded.end()) return it->second;
  RoomClassifier c;
  c.name = name;
  if (name == "naive-bayes") {
    c.scene = std::make_shared<sbert::NaiveBayesClassifier>(sbert::NaiveBayesClassifier::Load(source));
  } else if (name == "reasoner") {
    reasoning::EmbeddedConfig e;
    e.tables = source;
    c.scene = std::make_shared<ReasonerRoomClassifier>(reasoning::EmbeddedReasoner::Make(e));
  } else if (name == "visual") {
    c.visual = VisualRoomClassifier::Load(source);
  } else {
    c.scene = std::make_shared<MemoClassifier>(LoadEmbeddingClassifier(source, name));
  }
  loaded.emplace(key, c);
  return c;
}

}  // namespace zsn::agent::eam
