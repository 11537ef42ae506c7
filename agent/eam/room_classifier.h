// The EAM's room classifier: one interface for every kind. It takes a
// frame's evidence (the names of the objects of one scene description, and
// the frame's pixels) and answers P(room type). One that reads the pixels
// answers once per frame, and the EAM writes that answer on the whole near
// view; one that reads the objects answers per description (the frame's C_t,
// or one per room region), written around the objects described. Kinds by
// name: agent/eam/room_classifiers.h.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/api/types.h"

namespace zsn::agent::sbert {
class SceneClassifier;
}

namespace zsn::agent::eam {

struct FrameEvidence {
  std::vector<std::string> objects;           // one description's object names (sorted, each once)
  const api::Image<uint8_t>* rgb = nullptr;   // the frame (given to classifiers that read pixels)
};

class RoomClassifier {
 public:
  virtual ~RoomClassifier() = default;
  // P(room type), api::kNumRoomTypes entries in api::AllRoomTypes order.
  virtual std::vector<double> Classify(const FrameEvidence& evidence) const = 0;
  // true: reads evidence.rgb, once per frame; false: reads evidence.objects.
  virtual bool reads_pixels() const { return false; }
  virtual std::string name() const = 0;
};

// An object-list classifier of the sbert module (sbert, naive Bayes, a
// test's fake) as a RoomClassifier.
std::shared_ptr<const RoomClassifier> FromSceneClassifier(std::shared_ptr<const sbert::SceneClassifier> scene);

}  // namespace zsn::agent::eam
