#include "agent/eam/room_classifiers.h"

#include <map>
#include <mutex>

#include "agent/sbert/classifier.h"
#include "core/error.h"

namespace zsn::agent::eam {
namespace {

class SceneRoomClassifier final : public RoomClassifier {
 public:
  explicit SceneRoomClassifier(std::shared_ptr<const sbert::SceneClassifier> scene) : scene_(std::move(scene)) {}
  std::vector<double> Classify(const FrameEvidence& e) const override { return scene_->Classify(e.objects); }
  std::string name() const override { return scene_->name(); }

 private:
  std::shared_ptr<const sbert::SceneClassifier> scene_;
};

}  // namespace

std::shared_ptr<const RoomClassifier> FromSceneClassifier(std::shared_ptr<const sbert::SceneClassifier> scene) {
  ZSN_CHECK(scene != nullptr);
  return std::make_shared<SceneRoomClassifier>(std::move(scene));
}

ClassifierRegistry& RoomClassifiers() {
  static ClassifierRegistry registry = [] {
    ClassifierRegistry r("room classifier");
    RegisterBuiltinRoomClassifiers(r);
    return r;
  }();
  return registry;
}

std::vector<api::ParamSpec> RoomClassifierParams() {
  const ClassifierRegistry& kinds = RoomClassifiers();
  std::vector<api::ParamSpec> p = {{"room_classifier", "sbert", "what classifies a frame: " + kinds.KnownNames()}};
  for (const ClassifierEntry* e : kinds.entries()) p = api::MergeSpecs(std::move(p), e->params, "the room classifier " + e->name);
  return p;
}

std::shared_ptr<const RoomClassifier> LoadRoomClassifier(const api::Params& given) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const RoomClassifier>> loaded;
  const api::Params p = api::Resolve(given, RoomClassifierParams());
  const std::string name = p.at("room_classifier").text();
  const ClassifierEntry& entry = RoomClassifiers().Get(name);
  std::string key = name;
  for (const api::ParamSpec& s : entry.params) key += "|" + s.name + "=" + p.at(s.name).ToString();
  std::lock_guard<std::mutex> lock(mutex);
  auto it = loaded.find(key);
  if (it != loaded.end()) return it->second;
  std::shared_ptr<const RoomClassifier> c = entry.make(p);
  ZSN_CHECK(c != nullptr);
  loaded.emplace(key, c);
  return c;
}

std::shared_ptr<const RoomClassifier> LoadRoomClassifier(const std::string& name) {
  return LoadRoomClassifier(api::Params{{"room_classifier", name}});
}

std::shared_ptr<const sbert::SceneClassifier> LoadEmbeddingClassifier(const std::string& dir, const std::string& name) {
  std::shared_ptr<const sbert::SentenceEncoder> encoder = sbert::SentenceEncoder::Load(dir);
  return std::make_shared<sbert::EmbeddingClassifier>(encoder, sbert::EmbeddingClassifier::SavedTemperature(dir), name);
}

}  // namespace zsn::agent::eam
