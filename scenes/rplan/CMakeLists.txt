zsn_module(NAME scenes_rplan
  SOURCES rplan_importer.cc
  DEPS zsn::scenes::r2v zsn::scenes::layout zsn::scenes::grid)
