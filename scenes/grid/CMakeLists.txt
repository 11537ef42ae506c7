zsn_module(NAME scenes_grid
  SOURCES floor_grid.cc
  DEPS zsn::scenes::layout OpenCV::core OpenCV::imgproc)
