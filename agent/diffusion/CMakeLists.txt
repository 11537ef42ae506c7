find_package(Torch REQUIRED)

# The runtime (what an agent links): grids, fills, the model and its sampler.
# It depends on sim/api only; reading floor plans and training live in training/.
zsn_module(NAME agent_diffusion
  SOURCES plan_grid.cc observation.cc fills.cc model.cc
  DEPS zsn::sim::api OpenCV::core
  PRIVATE_DEPS zsn::agent::sbert nlohmann_json::nlohmann_json OpenCV::imgproc ${TORCH_LIBRARIES})

add_subdirectory(training)
