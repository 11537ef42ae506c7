zsn_module(NAME scenes_r2v
  SOURCES r2v_importer.cc
  DEPS zsn::scenes::layout zsn::scenes::grid OpenCV::imgproc)
