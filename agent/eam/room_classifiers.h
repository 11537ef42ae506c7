// The room classifiers the EAM can use, by name (the paper's EAM ablation): a
// suite sets `room_classifier` and the EAM is built with the one named. Each
// kind is registered from its own file by a zsn_part(room_classifier ...)
// line in this folder's CMakeLists.txt, with its own flags:
//   sbert        the shipped fine-tuned sentence encoder (sbert_model), the default
//   sbert-base   the shipped base encoder before fine-tuning (sbert_base_model)
//   naive-bayes  object-presence naive Bayes (naive_bayes_model: counts from
//                `zsonbench train naive-bayes`)
//   reasoner     LLM-EAM: the Reasoner of agent/reasoning asked which room
//                type the objects describe (kClassify), every few frames
//                (EamConfig::classify_every); the embedded reasoner over the
//                commonsense tables (classifier_tables)
//   visual       GLIP-EAM: a room classifier on the whole RGB frame
//                (agent/eam/visual_room.h; visual_model, `zsonbench train visual-room`)
// A name not registered is an error naming it and the known names; a test
// adds its own with RoomClassifiers().Add.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agent/eam/room_classifier.h"
#include "core/params.h"
#include "core/registry.h"

namespace zsn::agent::sbert {
class SceneClassifier;
}

namespace zsn::agent::eam {

struct ClassifierEntry {
  std::string name;
  std::string summary;
  std::vector<api::ParamSpec> params;  // its own flags (a model's path), declared once
  // Loads it from the flags' values (every declared one present).
  std::function<std::shared_ptr<const RoomClassifier>(const api::Params&)> make;
};
using ClassifierRegistry = api::NamedRegistry<ClassifierEntry>;

// The registry: the kinds of this folder's zsn_part lines and any added since.
ClassifierRegistry& RoomClassifiers();
// Written by the build from the zsn_part(room_classifier ...) lines.
void RegisterBuiltinRoomClassifiers(ClassifierRegistry& registry);

// The flags: room_classifier (the kind by name, default sbert), then each
// registered kind's own.
std::vector<api::ParamSpec> RoomClassifierParams();

// The classifier the flags in `given` name (other names ignored, absent ones
// at their defaults), loaded once per process for one name and one set of its
// flags' values, and shared (classifiers are read-only: the workers' policies
// use the same instance).
std::shared_ptr<const RoomClassifier> LoadRoomClassifier(const api::Params& given = {});
// The same by name, with its flags at their defaults.
std::shared_ptr<const RoomClassifier> LoadRoomClassifier(const std::string& name);

// An embedding classifier from a checkpoint directory, with the temperature
// of its classifier.json (0.05 without one).
std::shared_ptr<const sbert::SceneClassifier> LoadEmbeddingClassifier(const std::string& dir, const std::string& name);

}  // namespace zsn::agent::eam
