// The followers' stuck recovery: three collisions in a row (by default) start
// a quarter turn, to alternating sides, then a step forward. Shared by
// PathFollower and FieldFollower.
#pragma once

#include <optional>
#include <vector>

#include "sim/api/types.h"

namespace zsn::agent {

class StuckRecovery {
 public:
  explicit StuckRecovery(int stuck_collisions = 3) : stuck_collisions_(stuck_collisions) {}
  // Called once a step with the observation's collided flag: the recovery's
  // next action while one is under way, else nullopt.
  std::optional<api::Action> Next(bool collided) {
    if (collided) {
      if (++in_a_row_ >= stuck_collisions_ && actions_.empty()) {
        const api::Action turn = (started_++ % 2 == 0) ? api::Action::kTurnLeft : api::Action::kTurnRight;
        actions_ = {api::Action::kMoveForward, turn, turn, turn};  // played back to front
        in_a_row_ = 0;
      }
    } else {
      in_a_row_ = 0;
    }
    if (actions_.empty()) return std::nullopt;
    const api::Action a = actions_.back();
    actions_.pop_back();
    return a;
  }
  bool active() const { return !actions_.empty(); }
  int started() const { return started_; }  // recoveries started so far

 private:
  int stuck_collisions_;
  int in_a_row_ = 0;
  int started_ = 0;
  std::vector<api::Action> actions_;
};

}  // namespace zsn::agent
