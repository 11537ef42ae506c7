zsn_module(NAME sim_nav
  SOURCES nav_grid.cc reachability.cc
  DEPS zsn::sim::api zsn::scenes::grid zsn::scenes::mesh OpenCV::core OpenCV::imgproc)
