find_package(Torch REQUIRED)

# Plans read and rasterised, training and evaluation: used by the command line
# and the benchmarks, never by an agent's runtime.
zsn_module(NAME agent_diffusion_training
  SOURCES rasterize.cc plan_data.cc plan_pairs.cc evaluate.cc train.cc
  DEPS zsn::agent::diffusion zsn::scenes::layout
  PRIVATE_DEPS zsn::scenes::dataset zsn::scenes::procgen OpenCV::imgproc ${TORCH_LIBRARIES})
