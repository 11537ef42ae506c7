zsn_module(NAME scenes_furnish
  SOURCES priors.cc furnisher.cc
  DEPS zsn::scenes::layout zsn::scenes::grid zsn::scenes::procgen OpenCV::imgproc)
