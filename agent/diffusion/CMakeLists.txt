find_package(Torch REQUIRED)

zsn_module(NAME agent_diffusion
  SOURCES plan_grid.cc observation.cc fills.cc plan_data.cc evaluate.cc model.cc train.cc
  DEPS zsn::sim::api zsn::scenes::layout OpenCV::core
  PRIVATE_DEPS zsn::agent::sbert zsn::scenes::dataset zsn::scenes::procgen nlohmann_json::nlohmann_json OpenCV::imgproc
               ${TORCH_LIBRARIES})
