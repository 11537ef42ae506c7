find_path(ZSN_BULLET_INCLUDE_DIR btBulletDynamicsCommon.h PATH_SUFFIXES bullet REQUIRED)
find_library(ZSN_BULLET_DYNAMICS BulletDynamics REQUIRED)
find_library(ZSN_BULLET_COLLISION BulletCollision REQUIRED)
find_library(ZSN_BULLET_LINEARMATH LinearMath REQUIRED)
zsn_module(NAME sim_physics
  SOURCES robot_world.cc
  DEPS zsn::sim::api zsn::scenes::mesh
  PRIVATE_DEPS ${ZSN_BULLET_DYNAMICS} ${ZSN_BULLET_COLLISION} ${ZSN_BULLET_LINEARMATH})
target_include_directories(zsn_sim_physics PRIVATE ${ZSN_BULLET_INCLUDE_DIR})
