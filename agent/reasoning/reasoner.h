// The Reasoner: the decision module's one interface (the paper's MLLM
// Hierarchical Reasoning, MHR). Each request asks one structured question and
// every reply ranks the request's candidate ids, best first, with scores and
// a short reason:
//   kRooms      commonsense level: which room types would hold the target
//               (candidates: room types, id = api::RoomType);
//   kFrontiers  environment level: which frontiers of the EAM to explore
//               (candidates: frontiers with their room vectors, the region
//               behind each (its room types' areas, its unknown area), path
//               lengths, the objects seen near them; a picture of the EAM);
//   kObjects    object level: near which detected objects to search inside a
//               likely room (candidates: objects; a picture of them);
//   kClassify   which room type a list of objects describes (LLM-EAM);
//   kChooseText which frontier to explore, from text only (no room vectors:
//               the LLM-only ablation).
// Backends by name (agent/reasoning/registry.h): embedded, openai, random,
// and a cache around any of them. A backend never throws for an expected
// failure (no network, a bad reply): the reply says `failed` with a status.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/taxonomy.h"

namespace zsn::agent::reasoning {

enum class Question { kRooms, kFrontiers, kObjects, kClassify, kChooseText };
// "rooms", "frontiers", "objects", "classify", "choose_text" (prompt file names).
const char* QuestionName(Question q);

struct Candidate {
  int id = 0;                            // what the reply ranks (a room type, a frontier's number, an object's)
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // plan frame, m
  double path_length = 0.0;              // m from the robot on the agent's map
  std::vector<double> rooms;             // P(room type) at the candidate (api::kNumRoomTypes) or empty: unknown
  std::vector<api::ObjectCategory> objects;  // seen near it (frontiers), or the object itself (kObjects)
  std::optional<api::RoomType> room;     // kRooms / kClassify: the room type this candidate is
  // kFrontiers: the unknown region the frontier opens onto (agent/eam/beyond.h):
  std::vector<double> beyond;            // m^2 of each room type expected there (api::kNumRoomTypes), or empty: not given
  double beyond_unknown = 0.0;           // m^2 of it the map knows nothing about
  double turn_cost = 0.0;                // m that the turns to set off toward it are worth (beside path_length)
};

struct Picture {
  std::string name;                // "eam", "objects"
  std::vector<unsigned char> png;  // encoded PNG
};

struct Request {
  Question question = Question::kRooms;
  api::ObjectCategory target = api::ObjectCategory::kChair;
  std::vector<Candidate> candidates;
  std::vector<api::RoomType> likely_rooms;    // the commonsense answer, for the later levels
  std::optional<api::RoomType> robot_room;    // the EAM's type under the robot, when it has one
  std::vector<api::ObjectCategory> objects;   // kClassify: the objects seen
  std::vector<Picture> pictures;              // only for backends that want them
};

struct Ranked {
  int id = 0;
  double score = 0.0;    // what the ranking is by (a backend's own scale)
  double chance = -1.0;  // the chance the target is found there, in [0, 1], where the backend gives one; < 0: none
};

struct Reply {
  std::vector<Ranked> ranked;  // best first; ids are candidate ids
  std::string reason;          // one short sentence
  bool failed = false;         // the backend gave no usable answer (status says why)
  std::string status;          // "" when answered; "timeout", "http 429", "malformed reply: ..."
  bool fallback = false;       // answered by the fallback (embedded) reasoner after a failure
  bool cache_hit = false;      // replayed from a response cache
  int prompt_tokens = 0;       // as the endpoint reported them (0 for local backends)
  int completion_tokens = 0;
};

class Reasoner {
 public:
  virtual ~Reasoner() = default;
  // A new episode: backends with randomness reseed here.
  virtual void Reset(uint64_t /*seed*/) {}
  virtual Reply Ask(const Request& request) = 0;
  // "embedded", "openai:<model>", ...: part of a response cache's key.
  virtual std::string name() const = 0;
  // Whether requests should carry the pictures (costly to draw).
  virtual bool wants_pictures() const { return false; }
  // Whether its replies carry chances (Ranked::chance): rank-only backends
  // (openai, random) give none.
  virtual bool gives_chances() const { return false; }
};

// Scripted fake for tests: replies with a function.
class ScriptedReasoner final : public Reasoner {
 public:
  using Script = std::function<Reply(const Request&)>;
  explicit ScriptedReasoner(Script script) : script_(std::move(script)) {}
  Reply Ask(const Request& r) override { return script_(r); }
  std::string name() const override { return "scripted"; }

 private:
  Script script_;
};

// The candidate ids of a request, in order.
std::vector<int> CandidateIds(const Request& request);

// One candidate per room type (id = the room type), for kRooms and kClassify.
std::vector<Candidate> RoomCandidates();

}  // namespace zsn::agent::reasoning
