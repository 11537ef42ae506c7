// The room classifiers that read a frame's objects: sbert, sbert-base,
// naive-bayes and reasoner (registered by zsn_part in CMakeLists.txt).
#include <map>
#include <mutex>

#include "agent/eam/room_classifiers.h"
#include "agent/reasoning/embedded.h"
#include "agent/sbert/classifier.h"
#include "agent/sbert/rooms.h"
#include "core/error.h"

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

// An embedding classifier of the checkpoint that `flag` names.
ClassifierEntry Encoder(const std::string& name, const std::string& flag, const std::string& dir,
                        const std::string& summary, const std::string& help) {
  return {name, summary, {{flag, dir, help}}, [name, flag](const api::Params& p) {
            return FromSceneClassifier(std::make_shared<MemoClassifier>(LoadEmbeddingClassifier(p.at(flag).text(), name)));
          }};
}

}  // namespace

void RegisterObjectRoomClassifiers(ClassifierRegistry& registry) {
  registry.Add(Encoder("sbert", "sbert_model", "agent/sbert/models/rooms",
                       "the fine-tuned sentence encoder on the frame's object list (the paper's EAM)",
                       "checkpoint of the fine-tuned encoder (room_classifier=sbert)"));
  registry.Add(Encoder("sbert-base", "sbert_base_model", "agent/sbert/models/base",
                       "the base sentence encoder before fine-tuning", "checkpoint of the base encoder (room_classifier=sbert-base)"));
  registry.Add({"naive-bayes", "object-presence naive Bayes over the object list",
                {{"naive_bayes_model", "agent/sbert/models/naive_bayes.json", "counts of the naive Bayes classifier"}},
                [](const api::Params& p) {
                  return FromSceneClassifier(std::make_shared<sbert::NaiveBayesClassifier>(
                      sbert::NaiveBayesClassifier::Load(p.at("naive_bayes_model").text())));
                }});
  registry.Add({"reasoner", "LLM-EAM: the embedded reasoner asked which room type the objects describe",
                {{"classifier_tables", reasoning::kCommonsensePath,
                  "the commonsense tables of the reasoner that classifies (room_classifier=reasoner)"}},
                [](const api::Params& p) {
                  reasoning::EmbeddedConfig e;
                  e.tables = p.at("classifier_tables").text();
                  return FromSceneClassifier(std::make_shared<ReasonerRoomClassifier>(reasoning::EmbeddedReasoner::Make(e)));
                }});
}

}  // namespace zsn::agent::eam
