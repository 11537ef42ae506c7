// The room classifiers the EAM can use for its scene descriptions, by name
// (the paper's EAM ablation): a suite sets `room_classifier` and the EAM is
// built with the one named.
//   sbert        the shipped fine-tuned sentence encoder (agent/sbert/models/rooms), the default
//   sbert-base   the shipped base encoder before fine-tuning (agent/sbert/models/base)
//   naive-bayes  object-presence naive Bayes, counts committed in
//                agent/sbert/models/naive_bayes.json (`zsonbench train naive-bayes`)
//   reasoner     LLM-EAM: the Reasoner of agent/reasoning asked which room
//                type the objects describe (kClassify), every few frames
//                (EamConfig::classify_every); the embedded reasoner (naive
//                Bayes over its commonsense tables, agent/reasoning/models)
//   visual       GLIP-EAM: a room classifier on the whole RGB frame
//                (agent/eam/visual_room.h; agent/eam/models/visual_room,
//                `zsonbench train visual-room`)
// A name not in this list, or one not built, is an error naming it and the
// known names.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agent/eam/visual_room.h"
#include "agent/sbert/classifier.h"

namespace zsn::agent::eam {

struct ClassifierPaths {
  std::string sbert = "agent/sbert/models/rooms";
  std::string sbert_base = "agent/sbert/models/base";
  std::string naive_bayes = "agent/sbert/models/naive_bayes.json";
  std::string visual = "agent/eam/models/visual_room";
  std::string commonsense = "agent/reasoning/models/commonsense.json";  // room_classifier = reasoner
};

// What classifies a frame: a scene classifier of its objects' names, or (visual) one of its pixels.
struct RoomClassifier {
  std::string name;
  std::shared_ptr<const sbert::SceneClassifier> scene;
  std::shared_ptr<const VisualRoomClassifier> visual;
};

const std::vector<std::string>& RoomClassifierNames();

// Loaded once per process and shared (the classifiers are read-only):
// policies of one worker use the same instance.
RoomClassifier LoadRoomClassifier(const std::string& name, const ClassifierPaths& paths = {});

// An embedding classifier from a checkpoint directory, with the temperature
// of its classifier.json (0.05 without one).
std::shared_ptr<const sbert::SceneClassifier> LoadEmbeddingClassifier(const std::string& dir, const std::string& name);

}  // namespace zsn::agent::eam
