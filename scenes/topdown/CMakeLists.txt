zsn_module(NAME scenes_topdown
  SOURCES topdown.cc
  DEPS zsn::scenes::layout OpenCV::core OpenCV::imgproc OpenCV::imgcodecs)
