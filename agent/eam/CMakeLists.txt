find_package(Torch REQUIRED)

zsn_module(NAME agent_eam
  SOURCES beyond.cc eam.cc inpainter_input.cc plan_window.cc room_classifiers.cc visual_room.cc
  DEPS zsn::sim::api zsn::agent::perception zsn::agent::mapping zsn::agent::sbert zsn::agent::diffusion OpenCV::core
  PRIVATE_DEPS zsn::agent::reasoning OpenCV::imgproc nlohmann_json::nlohmann_json ${TORCH_LIBRARIES})

add_subdirectory(training)
