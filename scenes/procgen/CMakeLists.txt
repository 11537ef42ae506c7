zsn_module(NAME scenes_procgen
  SOURCES house_generator.cc
  DEPS zsn::scenes::layout zsn::scenes::grid)
