zsn_module(NAME scenes_dataset
  SOURCES batch_import.cc
  DEPS zsn::scenes::r2v zsn::scenes::rplan)
