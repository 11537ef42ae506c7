zsn_module(NAME scenes_furnish
  SOURCES priors.cc furnisher.cc
  DEPS zsn::scenes::layout zsn::scenes::grid zsn::scenes::procgen OpenCV::imgproc)
target_compile_definitions(zsn_scenes_furnish PRIVATE ZSN_SOURCE_DIR="${ZSN_SOURCE_ROOT}")
