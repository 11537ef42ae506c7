zsn_module(NAME benchmark_metrics
  SOURCES metrics.cc clustered.cc room_map_metrics.cc failure_reasons.cc
  DEPS zsn::sim::api zsn::agent::api OpenCV::core)
