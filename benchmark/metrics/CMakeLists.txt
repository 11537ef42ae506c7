zsn_module(NAME benchmark_metrics
  SOURCES metrics.cc clustered.cc room_map_metrics.cc
  DEPS zsn::sim::api OpenCV::core)
