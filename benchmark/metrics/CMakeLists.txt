zsn_module(NAME benchmark_metrics
  SOURCES metrics.cc
  DEPS zsn::sim::api)
