#include "agent/eam/room_classifiers.h"

#include <map>
#include <mutex>

#include "sim/api/error.h"

namespace zsn::agent::eam {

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
    throw Error("room classifier \"reasoner\" (LLM-EAM) asks the Reasoner of agent/reasoning, which is not built yet");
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
  } else if (name == "visual") {
    c.visual = VisualRoomClassifier::Load(source);
  } else {
    c.scene = LoadEmbeddingClassifier(source, name);
  }
  loaded.emplace(key, c);
  return c;
}

}  // namespace zsn::agent::eam
