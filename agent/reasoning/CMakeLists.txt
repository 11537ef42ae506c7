find_package(CURL REQUIRED)
zsn_module(NAME agent_reasoning
  SOURCES commonsense.cc prompts.cc embedded.cc cache.cc openai.cc registry.cc pictures.cc
  DEPS zsn::sim::api OpenCV::core
  PRIVATE_DEPS CURL::libcurl OpenCV::imgproc OpenCV::imgcodecs nlohmann_json::nlohmann_json)
add_subdirectory(training)
