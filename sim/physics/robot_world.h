// The physical world of one episode (Bullet): the house's walls as a static
// triangle mesh, the floor as a plane (a thin mesh floor lets a body fall
// through at one substep), furniture as boxes, and a differential-drive robot:
// a cylinder of radius 0.18 m and height 0.88 m driven by left and right wheel
// speeds integrated over fixed substeps, so a collision stops or slides it.
// The robot moves in the floor plane (its height and tilt are locked).
// Bullet stays inside this module (pimpl).
#pragma once

#include <memory>

#include "scenes/layout/layout.h"
#include "scenes/mesh/house_mesh.h"
#include "sim/api/types.h"

namespace zsn::sim {

struct RobotConfig {
  double radius = 0.18;
  double height = 0.88;
  double wheel_base = 0.30;       // metres between the wheels
  double forward_speed = 0.5;     // m/s for move_forward
  double turn_speed = M_PI / 3;   // rad/s for turns
  double forward_step = 0.25;     // metres per move_forward
  double turn_step = M_PI / 6;    // radians per turn (30 degrees)
  double substep = 1.0 / 60.0;    // seconds
};

struct StepResult {
  // DriveTwist: touched an obstacle during the step. Act: the action was cut
  // short by contact (a move ended more than a tenth of its length away from
  // where it would have in free space, stopped or slid; a turn fell short by
  // more than a tenth); brushing a wall while turning is no collision.
  bool collided = false;
  double moved = 0.0;        // metres actually travelled
  double turned = 0.0;       // radians actually turned
};

class RobotWorld {
 public:
  // Walls from the mesh's wall parts (a static triangle mesh), furniture as a
  // box per layout object (the size its model was fitted to); pieces entirely
  // above the robot, such as pictures, are left out.
  static std::unique_ptr<RobotWorld> Make(const scenes::HouseMesh& mesh, const scenes::Layout& layout,
                                          const RobotConfig& config = {});
  ~RobotWorld();
  RobotWorld(const RobotWorld&) = delete;
  RobotWorld& operator=(const RobotWorld&) = delete;

  void Reset(const api::Pose& pose);
  api::Pose pose() const;
  // One discrete action (stop does nothing).
  StepResult Act(api::Action action);
  // Continuous control: wheel speeds (m/s) held for `seconds`.
  StepResult Drive(double left, double right, double seconds);
  // Linear (m/s) and angular (rad/s) velocity held for `seconds`.
  StepResult DriveTwist(double v, double omega, double seconds);

  const RobotConfig& config() const;

 private:
  struct Impl;
  explicit RobotWorld(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The Bullet version linked ("3.24"), for run.json.
std::string BulletVersion();

}  // namespace zsn::sim
