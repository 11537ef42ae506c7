#include "sim/physics/robot_world.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <vector>

#include "core/error.h"

namespace zsn::sim {
namespace {

double WrapAngle(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}

}  // namespace

struct RobotWorld::Impl {
  RobotConfig config;
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::unique_ptr<btTriangleMesh> wall_triangles;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> statics;
  std::vector<std::unique_ptr<btDefaultMotionState>> motion_states;
  std::unique_ptr<btRigidBody> robot;
  const btRigidBody* floor = nullptr;
  double yaw = 0.0;  // integrated heading (the body's own rotation is locked but read back)

  ~Impl() {
    if (world) {
      if (robot) world->removeRigidBody(robot.get());
      for (auto& b : statics) world->removeRigidBody(b.get());
    }
  }

  btRigidBody* AddStatic(btCollisionShape* shape, const btTransform& t) {
    motion_states.push_back(std::make_unique<btDefaultMotionState>(t));
    btRigidBody::btRigidBodyConstructionInfo info(0.0, motion_states.back().get(), shape);
    info.m_friction = 0.0;  // slide along walls
    statics.push_back(std::make_unique<btRigidBody>(info));
    world->addRigidBody(statics.back().get());
    return statics.back().get();
  }

  bool Touching() {
    const int n = dispatcher->getNumManifolds();
    for (int i = 0; i < n; ++i) {
      btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
      if (m->getBody0() != robot.get() && m->getBody1() != robot.get()) continue;
      if (m->getBody0() == floor || m->getBody1() == floor) continue;  // standing is no collision
      for (int k = 0; k < m->getNumContacts(); ++k) {
        if (m->getContactPoint(k).getDistance() < 0.005f) return true;
      }
    }
    return false;
  }
};

RobotWorld::RobotWorld(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RobotWorld::~RobotWorld() = default;
const RobotConfig& RobotWorld::config() const { return impl_->config; }

std::unique_ptr<RobotWorld> RobotWorld::Make(const scenes::HouseMesh& mesh, const scenes::Layout& layout,
                                             const RobotConfig& config) {
  auto w = std::make_unique<Impl>();
  w->config = config;
  w->collision_config = std::make_unique<btDefaultCollisionConfiguration>();
  w->dispatcher = std::make_unique<btCollisionDispatcher>(w->collision_config.get());
  w->broadphase = std::make_unique<btDbvtBroadphase>();
  w->solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  w->world = std::make_unique<btDiscreteDynamicsWorld>(w->dispatcher.get(), w->broadphase.get(), w->solver.get(),
                                                       w->collision_config.get());
  w->world->setGravity(btVector3(0, 0, -9.81));

  // The floor: an infinite plane at z = 0.
  w->shapes.push_back(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0));
  w->floor = w->AddStatic(w->shapes.back().get(), btTransform::getIdentity());

  // Walls: one static triangle mesh.
  w->wall_triangles = std::make_unique<btTriangleMesh>();
  int triangles = 0;
  for (const scenes::MeshPart& part : mesh.parts) {
    if (part.kind != scenes::MeshKind::kWall) continue;
    for (size_t i = 0; i + 2 < part.indices.size(); i += 3) {
      const auto& a = part.vertices[part.indices[i]];
      const auto& b = part.vertices[part.indices[i + 1]];
      const auto& c = part.vertices[part.indices[i + 2]];
      // Only what the robot's body can meet.
      const float zmin = std::min({a.z(), b.z(), c.z()});
      if (zmin > config.height + 0.02) continue;
      w->wall_triangles->addTriangle(btVector3(a.x(), a.y(), a.z()), btVector3(b.x(), b.y(), b.z()),
                                     btVector3(c.x(), c.y(), c.z()));
      ++triangles;
    }
  }
  if (triangles > 0) {
    w->shapes.push_back(std::make_unique<btBvhTriangleMeshShape>(w->wall_triangles.get(), true));
    w->AddStatic(w->shapes.back().get(), btTransform::getIdentity());
  }

  // Furniture: a box per piece.
  for (const scenes::ObjectInstance& o : layout.objects) {
    if (o.position.z() > config.height) continue;
    w->shapes.push_back(std::make_unique<btBoxShape>(btVector3(0.5 * o.size.x(), 0.5 * o.size.y(), 0.5 * o.size.z())));
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(o.position.x(), o.position.y(), o.position.z() + 0.5 * o.size.z()));
    t.setRotation(btQuaternion(btVector3(0, 0, 1), o.yaw));
    w->AddStatic(w->shapes.back().get(), t);
  }

  // The robot: a z-axis cylinder, locked to the plane. Its collision radius is
  // kContactSlop larger than the robot, as Bullet lets touching bodies press up
  // to about that far into each other: the robot itself never overlaps.
  constexpr double kContactSlop = 0.015;
  w->shapes.push_back(std::make_unique<btCylinderShapeZ>(
      btVector3(config.radius + kContactSlop, config.radius + kContactSlop, 0.5 * config.height)));
  btCollisionShape* body_shape = w->shapes.back().get();
  const btScalar mass = 20.0;
  btVector3 inertia(0, 0, 0);
  body_shape->calculateLocalInertia(mass, inertia);
  w->motion_states.push_back(std::make_unique<btDefaultMotionState>(btTransform::getIdentity()));
  btRigidBody::btRigidBodyConstructionInfo info(mass, w->motion_states.back().get(), body_shape, inertia);
  info.m_friction = 0.0;
  w->robot = std::make_unique<btRigidBody>(info);
  w->robot->setActivationState(DISABLE_DEACTIVATION);
  w->robot->setLinearFactor(btVector3(1, 1, 0));
  w->robot->setAngularFactor(btVector3(0, 0, 1));
  w->robot->setCcdMotionThreshold(0.05);
  w->robot->setCcdSweptSphereRadius(0.1);
  w->world->addRigidBody(w->robot.get());
  auto out = std::unique_ptr<RobotWorld>(new RobotWorld(std::move(w)));
  out->Reset({0, 0, 0});
  return out;
}

void RobotWorld::Reset(const api::Pose& pose) {
  Impl& w = *impl_;
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(pose.x, pose.y, 0.5 * w.config.height + 0.002));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), pose.yaw));
  w.robot->setWorldTransform(t);
  w.robot->getMotionState()->setWorldTransform(t);
  w.robot->setLinearVelocity(btVector3(0, 0, 0));
  w.robot->setAngularVelocity(btVector3(0, 0, 0));
  w.robot->clearForces();
  w.yaw = WrapAngle(pose.yaw);
  w.world->updateSingleAabb(w.robot.get());
}

api::Pose RobotWorld::pose() const {
  const btTransform& t = impl_->robot->getWorldTransform();
  return {t.getOrigin().x(), t.getOrigin().y(), impl_->yaw};
}

StepResult RobotWorld::DriveTwist(double v, double omega, double seconds) {
  Impl& w = *impl_;
  StepResult result;
  const int steps = std::max(1, static_cast<int>(std::lround(seconds / w.config.substep)));
  btVector3 last = w.robot->getWorldTransform().getOrigin();
  for (int i = 0; i < steps; ++i) {
    const double yaw = w.yaw;
    w.robot->setLinearVelocity(btVector3(v * std::cos(yaw), v * std::sin(yaw), 0));
    w.robot->setAngularVelocity(btVector3(0, 0, omega));
    w.world->stepSimulation(w.config.substep, 0, w.config.substep);
    // Heading from the body (contacts may have stopped the turn).
    const btQuaternion q = w.robot->getWorldTransform().getRotation();
    const double new_yaw = WrapAngle(2.0 * std::atan2(q.z(), q.w()));
    result.turned += WrapAngle(new_yaw - w.yaw);
    w.yaw = new_yaw;
    const btVector3 now = w.robot->getWorldTransform().getOrigin();
    result.moved += (now - last).length();
    last = now;
    if (w.Touching()) result.collided = true;
  }
  w.robot->setLinearVelocity(btVector3(0, 0, 0));
  w.robot->setAngularVelocity(btVector3(0, 0, 0));
  return result;
}

StepResult RobotWorld::Drive(double left, double right, double seconds) {
  const double v = 0.5 * (left + right);
  const double omega = (right - left) / impl_->config.wheel_base;
  return DriveTwist(v, omega, seconds);
}

StepResult RobotWorld::Act(api::Action action) {
  const RobotConfig& c = impl_->config;
  switch (action) {
    case api::Action::kStop:
      return {};
    case api::Action::kMoveForward: {
      // Collided: contact moved the robot more than a tenth of the step off
      // the straight line's end (stopped or slid along something).
      const api::Pose before = pose();
      StepResult r = DriveTwist(c.forward_speed, 0.0, c.forward_step / c.forward_speed);
      const api::Pose after = pose();
      const double ex = before.x + c.forward_step * std::cos(before.yaw) - after.x;
      const double ey = before.y + c.forward_step * std::sin(before.yaw) - after.y;
      r.collided = std::hypot(ex, ey) > 0.1 * c.forward_step;
      return r;
    }
    case api::Action::kTurnLeft:
    case api::Action::kTurnRight: {
      // Turning in place while touching a wall is no collision; a turn cut short is.
      StepResult r = DriveTwist(0.0, action == api::Action::kTurnLeft ? c.turn_speed : -c.turn_speed,
                                c.turn_step / c.turn_speed);
      r.collided = std::abs(r.turned) < 0.9 * c.turn_step;
      return r;
    }
  }
  throw Error("unknown action " + std::to_string(static_cast<int>(action)));
}

std::string BulletVersion() {
  const int v = btGetVersion();
  return std::to_string(v / 100) + "." + std::to_string(v % 100);
}

}  // namespace zsn::sim
