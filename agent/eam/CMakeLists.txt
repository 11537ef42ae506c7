find_package(Torch REQUIRED)

zsn_module(NAME agent_eam
  SOURCES beyond.cc eam.cc inpainter_input.cc plan_window.cc room_classifiers.cc
  DEPS zsn::sim::api zsn::agent::api zsn::agent::perception zsn::agent::mapping zsn::agent::sbert zsn::agent::diffusion OpenCV::core
  PRIVATE_DEPS zsn::agent::reasoning OpenCV::imgproc nlohmann_json::nlohmann_json ${TORCH_LIBRARIES})
# The room classifiers (agent/eam/room_classifiers.h): one line each.
zsn_part_kind(room_classifier TARGET zsn_agent_eam NAMESPACE zsn::agent::eam REGISTRY ClassifierRegistry
  HEADER agent/eam/room_classifiers.h BUILTINS RegisterBuiltinRoomClassifiers)
zsn_part(room_classifier object_classifiers.cc RegisterObjectRoomClassifiers)
zsn_part(room_classifier visual_room.cc RegisterVisualRoomClassifier)

add_subdirectory(training)
