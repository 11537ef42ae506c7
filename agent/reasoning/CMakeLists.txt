find_package(CURL REQUIRED)
zsn_module(NAME agent_reasoning
  SOURCES commonsense.cc prompts.cc cache.cc registry.cc pictures.cc
  DEPS zsn::sim::api zsn::agent::api OpenCV::core
  PRIVATE_DEPS CURL::libcurl OpenCV::imgproc OpenCV::imgcodecs nlohmann_json::nlohmann_json)
# The reasoner backends (agent/reasoning/registry.h): one line each.
zsn_part_kind(reasoner TARGET zsn_agent_reasoning NAMESPACE zsn::agent::reasoning REGISTRY BackendRegistry
  HEADER agent/reasoning/registry.h BUILTINS RegisterBuiltinBackends)
zsn_part(reasoner embedded.cc RegisterEmbeddedReasoners)
zsn_part(reasoner openai.cc RegisterOpenAiReasoner)
add_subdirectory(training)
