zsn_module(NAME scenes_dataset
  SOURCES batch_import.cc house_stats.cc recipe.cc
  DEPS zsn::scenes::r2v zsn::scenes::rplan zsn::scenes::procgen zsn::scenes::furnish zsn::scenes::mesh tomlplusplus::tomlplusplus)
