find_package(Torch REQUIRED)

# Training the visual room classifier: renders frames in data set houses (it
# reads the scenes and their ground truth), so an agent never links it.
zsn_module(NAME agent_eam_training
  SOURCES visual_train.cc
  DEPS zsn::agent::eam
  PRIVATE_DEPS zsn::sim::env ${TORCH_LIBRARIES})
