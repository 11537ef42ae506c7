find_library(ZSN_OSMESA_LIBRARY OSMesa REQUIRED)
zsn_module(NAME sim_render
  SOURCES renderer.cc bare_draw.cc camera.cc
  DEPS zsn::sim::api zsn::scenes::mesh
  PRIVATE_DEPS ${ZSN_OSMESA_LIBRARY})
